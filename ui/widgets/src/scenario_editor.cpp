#include <ascent/widgets/scenario_editor.hpp>

#include "compact_combo_box.hpp"
#include "editor_support.hpp"

#include <ascent/document/messages.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/report.hpp>
#include <ascent/document/scenario_document.hpp>

#include <ascent/model/units.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <tuple>

namespace ascent::ui {

using model::Scenario;
using model::StageInput;

using namespace editor;

ScenarioEditor::ScenarioEditor(ScenarioDocument* document, QWidget* parent)
    : QWidget(parent)
    , m_document(document)
{
    buildUi();
    connect(m_document, &ScenarioDocument::scenarioChanged, this, [this] { refresh(); });
    connect(m_document, &ScenarioDocument::solutionChanged, this, [this] {
        updateDerived();
        updateMessages();
    });
    retranslateUi();
    refresh(true);
    updateDerived();
    updateMessages();
}

ScenarioEditor::~ScenarioEditor() = default;

// ---------------------------------------------------------------------------------------------------------
// Building

QLineEdit* ScenarioEditor::makeNumberEdit(QWidget* parent, int digits)
{
    auto* edit = new QLineEdit(parent);
    edit->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    edit->setClearButtonEnabled(false);
    edit->setMinimumWidth(fontMetrics().horizontalAdvance(QString(digits, u'0')));
    return edit;
}

void ScenarioEditor::connectTopField(QLineEdit* edit, const QString& field)
{
    connect(edit, &QLineEdit::textEdited, this,
            [this, edit, field](const QString& text) { topFieldEdited(edit, field, text); });
    connect(edit, &QLineEdit::editingFinished, m_document, &ScenarioDocument::closeEditRun);
}

QSize ScenarioEditor::minimumSizeHint() const
{
    const QWidget* content = m_scroll->widget();
    const int width = content->minimumSizeHint().width() + m_scroll->verticalScrollBar()->sizeHint().width() +
                      2 * m_scroll->frameWidth();
    return {width, QWidget::minimumSizeHint().height()};
}

void ScenarioEditor::buildUi()
{
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->viewport()->installEventFilter(this); // the stage buttons' rows follow its width
    m_scroll = scroll;
    outer->addWidget(scroll);
    auto* content = new QWidget(scroll);
    scroll->setWidget(content);
    auto* layout = new QVBoxLayout(content);

    // The vehicle as a whole.
    m_vehicleGroup = new QGroupBox(content);
    auto* form = new QFormLayout(m_vehicleGroup);
    form->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
    m_titleLabel = new QLabel(m_vehicleGroup);
    m_title = new QLineEdit(m_vehicleGroup);
    form->addRow(m_titleLabel, m_title);
    m_titleLabel->setBuddy(m_title);
    connect(m_title, &QLineEdit::textEdited, this, [this](const QString& text) {
        m_document->editField(
            QStringLiteral("title"),
            [&](Scenario& s) {
                s.title = text.toStdString();
                s.titles.clear(); // typed, the title is the person's in every language
            },
            tr("Edit title"));
    });
    connect(m_title, &QLineEdit::editingFinished, m_document, &ScenarioDocument::closeEditRun);

    m_payloadLabel = new QLabel(m_vehicleGroup);
    m_payload = makeNumberEdit(m_vehicleGroup);
    form->addRow(m_payloadLabel, m_payload);
    m_payloadLabel->setBuddy(m_payload);
    connectTopField(m_payload, QStringLiteral("payload_mass"));

    m_launchLabel = new QLabel(m_vehicleGroup);
    m_launch = makeNumberEdit(m_vehicleGroup);
    form->addRow(m_launchLabel, m_launch);
    m_launchLabel->setBuddy(m_launch);
    connectTopField(m_launch, QStringLiteral("launch_mass"));

    m_gravityLabel = new QLabel(m_vehicleGroup);
    m_gravity = new QComboBox(m_vehicleGroup);
    m_gravity->addItems({QString(), QString(), QString()});
    form->addRow(m_gravityLabel, m_gravity);
    m_gravityLabel->setBuddy(m_gravity);
    connect(m_gravity, &QComboBox::currentIndexChanged, this, &ScenarioEditor::gravityChosen);

    m_g0Label = new QLabel(m_vehicleGroup);
    m_g0 = makeNumberEdit(m_vehicleGroup);
    form->addRow(m_g0Label, m_g0);
    m_g0Label->setBuddy(m_g0);
    connectTopField(m_g0, QStringLiteral("g0"));

    m_radiusLabel = new QLabel(m_vehicleGroup);
    m_radius = makeNumberEdit(m_vehicleGroup);
    form->addRow(m_radiusLabel, m_radius);
    m_radiusLabel->setBuddy(m_radius);
    connectTopField(m_radius, QStringLiteral("earth_radius"));

    m_roundEarth = new QCheckBox(m_vehicleGroup);
    form->addRow(m_roundEarth);
    connect(m_roundEarth, &QCheckBox::toggled, this, &ScenarioEditor::roundEarthToggled);

    // The launch site gives the Earth's rotation to the orbit at burnout (inverse-square gravity).
    m_latitudeLabel = new QLabel(m_vehicleGroup);
    m_latitude = makeNumberEdit(m_vehicleGroup);
    form->addRow(m_latitudeLabel, m_latitude);
    m_latitudeLabel->setBuddy(m_latitude);
    connectTopField(m_latitude, QStringLiteral("launch_site.latitude_deg"));
    m_azimuthLabel = new QLabel(m_vehicleGroup);
    m_azimuth = makeNumberEdit(m_vehicleGroup);
    form->addRow(m_azimuthLabel, m_azimuth);
    m_azimuthLabel->setBuddy(m_azimuth);
    connectTopField(m_azimuth, QStringLiteral("launch_site.azimuth_deg"));
    layout->addWidget(m_vehicleGroup);

    // Fig. 4-11: λ, ε and I_sp only.
    m_dimensionlessBox = new QCheckBox(content);
    connect(m_dimensionlessBox, &QCheckBox::toggled, this, [this](bool on) {
        if (!m_updating)
            setDimensionless(on);
    });
    layout->addWidget(m_dimensionlessBox);
    m_dimensionlessGroup = new QGroupBox(content);
    auto* dform = new QFormLayout(m_dimensionlessGroup);
    m_lambdaLabel = new QLabel(m_dimensionlessGroup);
    m_lambda = makeNumberEdit(m_dimensionlessGroup);
    dform->addRow(m_lambdaLabel, m_lambda);
    m_lambdaLabel->setBuddy(m_lambda);
    m_epsilonLabel = new QLabel(m_dimensionlessGroup);
    m_epsilon = makeNumberEdit(m_dimensionlessGroup);
    dform->addRow(m_epsilonLabel, m_epsilon);
    m_epsilonLabel->setBuddy(m_epsilon);
    m_ispLabel = new QLabel(m_dimensionlessGroup);
    m_isp = makeNumberEdit(m_dimensionlessGroup);
    dform->addRow(m_ispLabel, m_isp);
    m_ispLabel->setBuddy(m_isp);
    const std::pair<QLineEdit*, QString> dimensionlessFields[] = {
        {m_lambda, QStringLiteral("payload_ratio")},
        {m_epsilon, QStringLiteral("stages[0].structural_ratio")},
        {m_isp, QStringLiteral("stages[0].isp")}};
    for (const auto& [edit, field] : dimensionlessFields) {
        connect(edit, &QLineEdit::textEdited, this,
                [this, field = field](const QString& text) { dimensionlessFieldEdited(field, text); });
        connect(edit, &QLineEdit::editingFinished, m_document, &ScenarioDocument::closeEditRun);
    }
    m_dimensionlessGroup->setVisible(false);
    layout->addWidget(m_dimensionlessGroup);

    // The stages, lowest first.
    m_stageGroup = new QGroupBox(content);
    auto* stageLayout = new QVBoxLayout(m_stageGroup);
    // The cells are widgets: Tab goes from one to the next (updateTabOrder), not from index to index.
    m_stageTable = makeStageCellTable(stageColumns, m_stageGroup);
    m_stageTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_stageTable->setSelectionMode(QAbstractItemView::SingleSelection);
    m_stageTable->installEventFilter(this);
    stageLayout->addWidget(m_stageTable);
    m_stageButtons = new QGridLayout;
    m_add = new QPushButton(m_stageGroup);
    m_remove = new QPushButton(m_stageGroup);
    m_up = new QPushButton(m_stageGroup);
    m_down = new QPushButton(m_stageGroup);
    m_stageButtons->setColumnStretch(4, 1);
    m_stageButtons->setHorizontalSpacing(4); // one row at the editor's default width, in both languages
    stageLayout->addLayout(m_stageButtons);
    connect(m_add, &QPushButton::clicked, this, &ScenarioEditor::addStage);
    connect(m_remove, &QPushButton::clicked, this, &ScenarioEditor::removeStage);
    connect(m_up, &QPushButton::clicked, this, &ScenarioEditor::moveStageUp);
    connect(m_down, &QPushButton::clicked, this, &ScenarioEditor::moveStageDown);
    connect(m_stageTable, &QTableWidget::itemSelectionChanged, this, [this] {
        const int row = selectedStage();
        const int n = int(m_rows.size());
        m_up->setEnabled(row > 0);
        m_down->setEnabled(row >= 0 && row + 1 < n);
    });
    layout->addWidget(m_stageGroup);

    // What only the numerical flight takes into account: the air, the drag, the altitude thrust, the turn.
    m_airGroup = new QGroupBox(content);
    auto* airForm = new QFormLayout(m_airGroup);
    airForm->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
    // Its labels are long ("Angle of attack α after the pitch-over (°)"): in a narrow editor a field goes
    // below its label rather than the form scrolling sideways.
    airForm->setRowWrapPolicy(QFormLayout::WrapLongRows);
    m_atmosphereLabel = new QLabel(m_airGroup);
    m_atmosphere = new QComboBox(m_airGroup);
    m_atmosphere->addItems({QString(), QString()});
    airForm->addRow(m_atmosphereLabel, m_atmosphere);
    m_atmosphereLabel->setBuddy(m_atmosphere);
    connect(m_atmosphere, &QComboBox::currentIndexChanged, this, &ScenarioEditor::atmosphereChosen);
    m_airNote = new QLabel(m_airGroup);
    m_airNote->setWordWrap(true);
    m_airNote->setStyleSheet(QStringLiteral("QLabel { font-style: italic; }"));
    airForm->addRow(m_airNote);
    m_pitchOverBox = new QCheckBox(m_airGroup);
    airForm->addRow(m_pitchOverBox);
    connect(m_pitchOverBox, &QCheckBox::toggled, this, &ScenarioEditor::pitchOverToggled);
    m_pitchTimeLabel = new QLabel(m_airGroup);
    m_pitchTime = makeNumberEdit(m_airGroup);
    airForm->addRow(m_pitchTimeLabel, m_pitchTime);
    m_pitchTimeLabel->setBuddy(m_pitchTime);
    connectTopField(m_pitchTime, QStringLiteral("pitch_over.time"));
    m_pitchAngleLabel = new QLabel(m_airGroup);
    m_pitchAngle = makeNumberEdit(m_airGroup);
    airForm->addRow(m_pitchAngleLabel, m_pitchAngle);
    m_pitchAngleLabel->setBuddy(m_pitchAngle);
    connectTopField(m_pitchAngle, QStringLiteral("pitch_over.flight_path_angle_deg"));
    m_pitchDurationLabel = new QLabel(m_airGroup);
    m_pitchDuration = makeNumberEdit(m_airGroup);
    airForm->addRow(m_pitchDurationLabel, m_pitchDuration);
    m_pitchDurationLabel->setBuddy(m_pitchDuration);
    connectTopField(m_pitchDuration, QStringLiteral("pitch_over.duration"));
    m_angleOfAttackLabel = new QLabel(m_airGroup);
    m_angleOfAttack = makeNumberEdit(m_airGroup);
    airForm->addRow(m_angleOfAttackLabel, m_angleOfAttack);
    m_angleOfAttackLabel->setBuddy(m_angleOfAttack);
    connectTopField(m_angleOfAttack, QStringLiteral("angle_of_attack_deg"));
    m_airTableLabel = new QLabel(m_airGroup);
    m_airTableLabel->setWordWrap(true);
    airForm->addRow(m_airTableLabel);
    m_airTable = makeStageCellTable(airColumns, m_airGroup);
    m_airTable->installEventFilter(this);
    airForm->addRow(m_airTable);
    m_liftTableLabel = new QLabel(m_airGroup);
    m_liftTableLabel->setWordWrap(true);
    airForm->addRow(m_liftTableLabel);
    m_liftTable = makeStageCellTable(liftColumns, m_airGroup);
    m_liftTable->installEventFilter(this);
    airForm->addRow(m_liftTable);
    layout->addWidget(m_airGroup);

    // What follows from the input, read-only.
    m_derivedGroup = new QGroupBox(content);
    auto* derivedLayout = new QVBoxLayout(m_derivedGroup);
    m_staleLabel = new QLabel(m_derivedGroup);
    m_staleLabel->setWordWrap(true);
    m_staleLabel->setStyleSheet(QStringLiteral("QLabel { color: #8a6d00; font-style: italic; }"));
    m_staleLabel->setVisible(false);
    derivedLayout->addWidget(m_staleLabel);
    m_derivedTable = new QTableWidget(derivedRows, 1, m_derivedGroup);
    m_derivedTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_derivedTable->setSelectionMode(QAbstractItemView::NoSelection);
    m_derivedTable->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    m_derivedTable->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    m_derivedTable->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // Sized once per update (updateDerived), not per cell: ResizeToContents re-measures every row on each
    // setText and made a keystroke cost 150 ms (callgrind, ascent-bench live_edit).
    m_derivedTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    m_derivedTable->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_derivedTable->setWordWrap(false);
    derivedLayout->addWidget(m_derivedTable);
    layout->addWidget(m_derivedGroup);

    m_messages = new QLabel(content);
    m_messages->setWordWrap(true);
    m_messages->setTextFormat(Qt::RichText);
    m_messages->setTextInteractionFlags(Qt::TextBrowserInteraction);
    connect(m_messages, &QLabel::linkActivated, this, &ScenarioEditor::focusField);
    m_messages->setStyleSheet(QStringLiteral("QLabel { color: #b71c1c; }"));
    layout->addWidget(m_messages);
    layout->addStretch();
}

void ScenarioEditor::createRow(int row)
{
    StageRow r;
    r.massForm = new CompactComboBox; // the forms in words in its list, their symbols in the cell
    r.massForm->addItems({QString(), QString(), QString()});
    r.firstMass = makeNumberEdit(nullptr, cellDigits);
    r.secondMass = makeNumberEdit(nullptr, cellDigits);
    r.propulsion = new QComboBox;
    r.propulsion->addItems({QString(), QString(), QString(), QString(), QString(), QString()});
    // As wide as the sea-level names ("I_sp (m/s)"), not the vacuum ones: the stage table fits the editor's
    // width at 800 px; the list that opens shows every name whole.
    r.propulsion->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    r.propulsion->setMinimumContentsLength(6);
    r.propulsionValue = makeNumberEdit(nullptr, cellDigits);
    r.massFlow = makeNumberEdit(nullptr, cellDigits);
    const std::pair<QWidget*, int> cells[] = {
        {r.massForm, MassFormColumn},     {r.firstMass, FirstMassColumn},   {r.secondMass, SecondMassColumn},
        {r.propulsion, PropulsionColumn}, {r.propulsionValue, ValueColumn}, {r.massFlow, FlowColumn}};
    for (const auto& [widget, column] : cells) {
        widget->setProperty(rowProperty, row);
        widget->setProperty(columnProperty, column);
        widget->installEventFilter(this);
        m_stageTable->setCellWidget(row, column, widget);
    }
    const std::pair<QLineEdit*, Slot> edits[] = {{r.firstMass, Slot::FirstMass},
                                                 {r.secondMass, Slot::SecondMass},
                                                 {r.propulsionValue, Slot::PropulsionValue},
                                                 {r.massFlow, Slot::MassFlow}};
    for (const auto& [edit, slot] : edits) {
        connect(edit, &QLineEdit::textEdited, this,
                [this, row, slot = slot](const QString& text) { stageFieldEdited(row, slot, text); });
        connect(edit, &QLineEdit::editingFinished, m_document, &ScenarioDocument::closeEditRun);
    }
    r.dragCoefficient = makeNumberEdit(nullptr, cellDigits);
    r.referenceArea = makeNumberEdit(nullptr, cellDigits);
    r.nozzleExitArea = makeNumberEdit(nullptr, cellDigits);
    r.coastBefore = makeNumberEdit(nullptr, cellDigits);
    const std::tuple<QLineEdit*, int, Slot> airCells[] = {
        {r.dragCoefficient, DragColumn, Slot::DragCoefficient},
        {r.referenceArea, ReferenceAreaColumn, Slot::ReferenceArea},
        {r.nozzleExitArea, NozzleExitAreaColumn, Slot::NozzleExitArea},
        {r.coastBefore, CoastColumn, Slot::CoastBefore}};
    for (const auto& [edit, column, slot] : airCells) {
        edit->setProperty(rowProperty, row);
        edit->setProperty(airColumnProperty, column);
        edit->installEventFilter(this);
        m_airTable->setCellWidget(row, column, edit);
        connect(edit, &QLineEdit::textEdited, this,
                [this, row, slot = slot](const QString& text) { stageFieldEdited(row, slot, text); });
        connect(edit, &QLineEdit::editingFinished, m_document, &ScenarioDocument::closeEditRun);
    }
    for (int column = 0; column < liftColumns; ++column) {
        QLineEdit* edit = makeNumberEdit(nullptr, cellDigits);
        r.lift[std::size_t(column)] = edit;
        edit->setProperty(rowProperty, row);
        edit->setProperty(liftColumnProperty, column);
        edit->installEventFilter(this);
        m_liftTable->setCellWidget(row, column, edit);
        const Slot slot = Slot(int(Slot::Lift) + column);
        connect(edit, &QLineEdit::textEdited, this,
                [this, row, slot](const QString& text) { stageFieldEdited(row, slot, text); });
        connect(edit, &QLineEdit::editingFinished, m_document, &ScenarioDocument::closeEditRun);
    }
    connect(r.massForm, &QComboBox::currentIndexChanged, this,
            [this, row](int i) { massFormChosen(row, i); });
    connect(r.propulsion, &QComboBox::currentIndexChanged, this,
            [this, row](int i) { propulsionChosen(row, i); });
    if (row > 0) {
        r.form = m_rows[row - 1].form;
        r.propulsionKind = m_rows[row - 1].propulsionKind;
    }
    m_rows[row] = r;
}

void ScenarioEditor::ensureRowCount(int count)
{
    const int old = int(m_rows.size());
    if (count == old)
        return;
    if (count < old) {
        for (int row = count; row < old; ++row) {
            for (int c = 0; c < stageColumns; ++c)
                if (QWidget* w = m_stageTable->cellWidget(row, c)) {
                    m_parseErrors.remove(w);
                    m_baseToolTips.remove(w);
                }
            for (QTableWidget* table : {m_airTable, m_liftTable})
                for (int c = 0; c < table->columnCount(); ++c)
                    if (QWidget* w = table->cellWidget(row, c)) {
                        m_parseErrors.remove(w);
                        m_baseToolTips.remove(w);
                    }
        }
        m_rows.resize(std::size_t(count));
        m_stageTable->setRowCount(count);
        m_airTable->setRowCount(count);
        m_liftTable->setRowCount(count);
    } else {
        m_stageTable->setRowCount(count);
        m_airTable->setRowCount(count);
        m_liftTable->setRowCount(count);
        m_rows.resize(std::size_t(count));
        for (int row = old; row < count; ++row)
            createRow(row);
    }
    retranslateUi();
    updateTabOrder();
}

/// The four stage buttons in one row where the editor is wide enough for it, else in two. The editor's
/// width decides, not the group's: a row wider than the editor would make the whole form scroll sideways.
void ScenarioEditor::placeStageButtons()
{
    const QPushButton* buttons[] = {m_add, m_remove, m_up, m_down};
    int spacing = m_stageButtons->horizontalSpacing();
    if (spacing < 0)
        spacing = style()->pixelMetric(QStyle::PM_LayoutHorizontalSpacing);
    int oneRow = 3 * spacing;
    for (const QPushButton* b : buttons)
        oneRow += b->sizeHint().width();
    const auto sides = [](const QMargins& m) { return m.left() + m.right(); };
    const int margins = sides(m_scroll->widget()->layout()->contentsMargins()) +
                        sides(m_stageGroup->contentsMargins()) +
                        sides(m_stageGroup->layout()->contentsMargins());
    const bool twoRows = oneRow > m_scroll->viewport()->width() - margins;
    if (twoRows == m_buttonsInTwoRows && m_stageButtons->count() > 0)
        return;
    m_buttonsInTwoRows = twoRows;
    for (QPushButton* b : {m_add, m_remove, m_up, m_down})
        m_stageButtons->removeWidget(b);
    m_stageButtons->addWidget(m_add, 0, 0);
    m_stageButtons->addWidget(m_remove, 0, 1);
    m_stageButtons->addWidget(m_up, twoRows ? 1 : 0, twoRows ? 0 : 2);
    m_stageButtons->addWidget(m_down, twoRows ? 1 : 0, twoRows ? 1 : 3);
}

void ScenarioEditor::updateTabOrder()
{
    std::vector<QWidget*> chain{m_title,  m_payload,    m_launch,   m_gravity, m_g0,
                                m_radius, m_roundEarth, m_latitude, m_azimuth, m_dimensionlessBox,
                                m_lambda, m_epsilon,    m_isp};
    for (const StageRow& r : m_rows)
        chain.insert(chain.end(),
                     {r.massForm, r.firstMass, r.secondMass, r.propulsion, r.propulsionValue, r.massFlow});
    chain.insert(chain.end(), {m_add, m_remove, m_up, m_down, m_atmosphere, m_pitchOverBox, m_pitchTime,
                               m_pitchAngle, m_pitchDuration, m_angleOfAttack});
    for (const StageRow& r : m_rows)
        chain.insert(chain.end(), {r.dragCoefficient, r.referenceArea, r.nozzleExitArea, r.coastBefore});
    for (const StageRow& r : m_rows)
        chain.insert(chain.end(), r.lift.begin(), r.lift.end());
    chain.push_back(m_derivedTable);
    for (std::size_t i = 1; i < chain.size(); ++i)
        setTabOrder(chain[i - 1], chain[i]);
}

} // namespace ascent::ui
