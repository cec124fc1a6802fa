#include <ascent/widgets/scenario_editor.hpp>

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

namespace {

constexpr char rowProperty[] = "ascentStageRow";
constexpr char columnProperty[] = "ascentStageColumn";
constexpr char invalidProperty[] = "ascentInvalid";
constexpr char airColumnProperty[] = "ascentAirColumn";
constexpr char liftColumnProperty[] = "ascentLiftColumn";

/// The dimensionless mode's launch mass. Any scale gives the same λ, ε, μ and V_f/I_sp (4.86, 4.87).
constexpr double dimensionlessLaunchMass = 1000.0;

/// The digits a table cell's edit shows at least, "6272" or "0.2755": narrow enough for six columns of
/// the stage table at the editor's default width. The form's own edits show ten.
constexpr int cellDigits = 7;

/// λ = m_PL / m_1 (4.78) with m_PL + m_1 = m0: m_PL = λ/(1 + λ)·m0 and m_1 = m0 − m_PL. This maps λ and ε to
/// masses exactly, so the solution's λ_1 and ε_1 are the numbers typed.
void setPayloadRatio(Scenario& s, double payloadRatio)
{
    s.payloadMass = payloadRatio / (1.0 + payloadRatio) * dimensionlessLaunchMass;
    s.stages[0].stageMass = dimensionlessLaunchMass - s.payloadMass;
}

enum StageColumn {
    MassFormColumn,
    FirstMassColumn,
    SecondMassColumn,
    PropulsionColumn,
    ValueColumn,
    FlowColumn
};
constexpr int stageColumns = 6;

enum AirColumn { DragColumn, ReferenceAreaColumn, NozzleExitAreaColumn };
constexpr int airColumns = 3;
constexpr int liftColumns = 5;

enum DerivedRow {
    LaunchMassRow,
    BurnoutMassRow,
    PayloadMassRow,
    MassRatioRow,
    PayloadRatioRow,
    StructuralRatioRow,
    EmptyFractionRow,
    PropellantFractionRow,
    PayloadFractionRow,
    ExistenceRow,
    IspRow,
    IspSecondsRow,
    ThrustRow,
    BurnTimeRow,
    ThrustToWeightRow,
    IdealVelocityRow,
    BurnoutVelocityRow,
    BurnoutAltitudeRow,
    ApogeeRow,
    ApogeeTimeRow,
    derivedRows
};

std::optional<double> StageInput::*stageMember(const QString& key)
{
    if (key == u"empty_mass")
        return &StageInput::emptyMass;
    if (key == u"propellant_mass")
        return &StageInput::propellantMass;
    if (key == u"stage_mass")
        return &StageInput::stageMass;
    if (key == u"structural_ratio")
        return &StageInput::structuralRatio;
    if (key == u"isp")
        return &StageInput::isp;
    if (key == u"isp_seconds")
        return &StageInput::ispSeconds;
    if (key == u"thrust")
        return &StageInput::thrust;
    if (key == u"mass_flow")
        return &StageInput::massFlow;
    if (key == u"drag_coefficient")
        return &StageInput::dragCoefficient;
    if (key == u"reference_area")
        return &StageInput::referenceArea;
    if (key == u"nozzle_exit_area")
        return &StageInput::nozzleExitArea;
    if (key == u"induced_drag_factor")
        return &StageInput::inducedDragFactor;
    if (key == u"optimal_lift_coefficient")
        return &StageInput::optimalLiftCoefficient;
    if (key == u"lift_curve_slope")
        return &StageInput::liftCurveSlope;
    if (key == u"hypersonic_lift_constant")
        return &StageInput::hypersonicLiftConstant;
    if (key == u"hypersonic_drag_constant")
        return &StageInput::hypersonicDragConstant;
    return nullptr;
}

bool isMassKey(const QString& key)
{
    return key == u"empty_mass" || key == u"propellant_mass" || key == u"stage_mass" ||
           key == u"structural_ratio";
}

bool isPropulsionKey(const QString& key)
{
    return key == u"isp" || key == u"isp_seconds" || key == u"thrust";
}

using MassForm = ScenarioEditor::MassForm;
using Propulsion = ScenarioEditor::Propulsion;

std::pair<const char*, const char*> massKeys(MassForm form)
{
    switch (form) {
    case MassForm::EmptyAndPropellant:
        return {"empty_mass", "propellant_mass"};
    case MassForm::StageMassAndRatio:
        return {"stage_mass", "structural_ratio"};
    case MassForm::StageMassAndPropellant:
        return {"stage_mass", "propellant_mass"};
    }
    return {"empty_mass", "propellant_mass"};
}

const char* propulsionKey(Propulsion p)
{
    switch (p) {
    case Propulsion::IspMetresPerSecond:
        return "isp";
    case Propulsion::IspSeconds:
        return "isp_seconds";
    case Propulsion::Thrust:
        return "thrust";
    }
    return "isp";
}

bool formUses(MassForm form, const char* key)
{
    const auto keys = massKeys(form);
    return qstrcmp(keys.first, key) == 0 || qstrcmp(keys.second, key) == 0;
}

/// The form the stage's keys say, or `fallback` where they leave it open (a field just cleared).
MassForm massFormOf(const StageInput& in, MassForm fallback)
{
    if (in.structuralRatio)
        return MassForm::StageMassAndRatio;
    if (in.emptyMass)
        return MassForm::EmptyAndPropellant;
    if (in.stageMass && in.propellantMass)
        return MassForm::StageMassAndPropellant;
    if (in.stageMass)
        return formUses(fallback, "stage_mass") ? fallback : MassForm::StageMassAndRatio;
    if (in.propellantMass)
        return formUses(fallback, "propellant_mass") ? fallback : MassForm::EmptyAndPropellant;
    return fallback;
}

Propulsion propulsionOf(const StageInput& in, Propulsion fallback)
{
    if (in.isp)
        return Propulsion::IspMetresPerSecond;
    if (in.ispSeconds)
        return Propulsion::IspSeconds;
    if (in.thrust)
        return Propulsion::Thrust;
    return fallback;
}

/// Rounds a converted value to `significant` digits so that a unit or form switch shows a readable number
/// (the change, below 1e-9 relative, is far under any printed digit).
double rounded(double value, int significant = 10)
{
    if (!std::isfinite(value) || value == 0.0)
        return value;
    return QString::number(value, 'g', significant).toDouble();
}

QLocale inputLocale()
{
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale;
}

/// The text an input shows for a value: every digit that matters, the language's separator, no grouping.
QString inputText(double value, int significant)
{
    if (significant > 0)
        value = rounded(value, significant);
    if (value == 0.0)
        value = 0.0;
    return inputLocale().toString(value, 'f', QLocale::FloatingPointShortest);
}

QString fieldPath(int stage, const QString& key)
{
    return QStringLiteral("stages[%1].%2").arg(stage).arg(key);
}

/// Makes a table exactly as tall as its rows: the form scrolls as a whole, not table by table.
void fitHeight(QTableWidget* table)
{
    table->verticalHeader()->resizeSections(QHeaderView::ResizeToContents);
    int height = 2 * table->frameWidth() + table->horizontalHeader()->sizeHint().height() +
                 table->verticalHeader()->length();
    // Room for the horizontal scroll bar whenever it may appear: measured before the table is shown, its
    // visibility is not known yet, and a bar that appears later would hide the last row.
    if (table->horizontalScrollBarPolicy() != Qt::ScrollBarAlwaysOff)
        height += table->horizontalScrollBar()->sizeHint().height();
    table->setFixedHeight(height);
}

/// A table of one row of cell widgets per stage, as wide as the editor and as tall as its rows: the stage,
/// air and lift tables. fitColumns shares its width among the columns on every resize; its size hint is
/// the width at which every header fits on one line.
class StageCellTable final : public QTableWidget {
public:
    using QTableWidget::QTableWidget;
    QSize sizeHint() const override { return {bestWidth, QTableWidget::sizeHint().height()}; }
    int bestWidth = 0;
};

constexpr int headerTextRole = Qt::UserRole; ///< a header's whole text, the shown one may be wrapped

QString headerText(const QTableWidget* table, int column)
{
    const QTableWidgetItem* item = table->horizontalHeaderItem(column);
    if (!item)
        return {};
    const QVariant whole = item->data(headerTextRole);
    return whole.isValid() ? whole.toString() : item->text();
}

/// The header's room around its text: what its size hint adds to the widest line.
int headerPadding(const QTableWidget* table, int column)
{
    const QHeaderView* header = table->horizontalHeader();
    const QTableWidgetItem* item = table->horizontalHeaderItem(column);
    int widest = 0;
    for (const QString& line : (item ? item->text() : QString()).split(u'\n'))
        widest = std::max(widest, header->fontMetrics().horizontalAdvance(line));
    return std::max(0, header->sectionSizeHint(column) - widest);
}

/// The words of a text, a formula in it one of them: no break beside an operator ("m_E / m_0", "μ = …"),
/// inside brackets ("(m_0 g_0)", "(4.8, 4.13)") nor before a unit's ("m_0 (kg)"; an equation's may go on).
/// For the derived rows' names; the stage tables' headers break at every space, since their narrowest is the
/// editor's, and the window's, least width ("ṁ_P (kg/s)" on two lines keeps it within 800 px).
QStringList unbreakableWords(const QString& text)
{
    static const QStringList operators = {QStringLiteral("/"), QStringLiteral("="), QStringLiteral("+"),
                                          QStringLiteral("−"), QStringLiteral("-"), QStringLiteral("·"),
                                          QStringLiteral("×")};
    QStringList words;
    int depth = 0; // of brackets open at the end of the last word
    bool glue = false;
    for (const QString& word : text.split(u' ', Qt::SkipEmptyParts)) {
        const bool isOperator = operators.contains(word);
        const bool unit = word.size() > 1 && word[0] == u'(' && !word[1].isDigit();
        if (!words.isEmpty() && (glue || isOperator || unit || depth > 0))
            words.back() += u' ' + word;
        else
            words << word;
        depth = std::max(0, depth + int(word.count(u'(')) - int(word.count(u')')));
        glue = isOperator;
    }
    return words;
}

/// The words broken into lines, each at most `room` wide where the words allow.
QString wrapped(const QStringList& words, const QFontMetrics& metrics, int room)
{
    QStringList lines;
    for (const QString& word : words) {
        if (!lines.isEmpty() && metrics.horizontalAdvance(lines.back() + u' ' + word) <= room)
            lines.back() += u' ' + word;
        else
            lines << word;
    }
    return lines.join(u'\n');
}

/// A row name of the derived numbers on lines of about 28 characters: the longest ran to 300 px, and the
/// table scrolled sideways in an editor a third of the window wide.
QString derivedRowName(const QTableWidget* table, const QString& text)
{
    const QFontMetrics metrics = table->verticalHeader()->fontMetrics();
    // Its formula stays on one line (unbreakableWords).
    return wrapped(unbreakableWords(text), metrics, 28 * metrics.averageCharWidth());
}

/// What a column needs: at least its cells' minimum and its header's longest word, at best its header on
/// one line.
struct ColumnNeed {
    int least = 0;
    int best = 0;
    int padding = 0;
};

ColumnNeed columnNeed(const QTableWidget* table, int column)
{
    ColumnNeed need;
    for (int row = 0; row < table->rowCount(); ++row)
        if (const QWidget* w = table->cellWidget(row, column))
            need.least = std::max({need.least, w->minimumWidth(), w->minimumSizeHint().width()});
    const QFontMetrics metrics = table->horizontalHeader()->fontMetrics();
    need.padding = headerPadding(table, column);
    const QString text = headerText(table, column);
    for (const QString& word : text.split(u' ', Qt::SkipEmptyParts))
        need.least = std::max(need.least, need.padding + metrics.horizontalAdvance(word));
    need.best = std::max(need.least, need.padding + metrics.horizontalAdvance(text));
    return need;
}

/// Shares the table's width among its columns so that all of them show and none scrolls sideways: each
/// gets its header's one-line width where there is room (the rest spread evenly), else shrinks towards
/// its least and its header wraps. The table is never narrower than its columns' least: below that the
/// editor scrolls as a whole. The per-table scroll bars this replaces were a visible part of a live-edit
/// frame (QScrollBar::paintEvent ≈ 9 %).
void fitColumns(QTableWidget* table)
{
    const int columns = table->columnCount();
    if (columns == 0)
        return;
    std::vector<ColumnNeed> needs(static_cast<std::size_t>(columns));
    int least = 0;
    int best = 0;
    for (int c = 0; c < columns; ++c) {
        needs[std::size_t(c)] = columnNeed(table, c);
        least += needs[std::size_t(c)].least;
        best += needs[std::size_t(c)].best;
    }
    QHeaderView* header = table->horizontalHeader();
    const QHeaderView* vertical = table->verticalHeader();
    const int chrome = 2 * table->frameWidth() + (vertical->isHidden() ? 0 : vertical->sizeHint().width());
    table->setMinimumWidth(chrome + least);
    if (auto* cells = dynamic_cast<StageCellTable*>(table); cells && cells->bestWidth != chrome + best) {
        cells->bestWidth = chrome + best;
        cells->updateGeometry();
    }
    const int available = std::max(least, table->width() - chrome);
    const QFontMetrics metrics = header->fontMetrics();
    int used = 0;
    for (int c = 0; c < columns; ++c) {
        const ColumnNeed& need = needs[std::size_t(c)];
        int width = 0;
        if (c + 1 == columns)
            width = available - used;
        else if (available >= best)
            width = need.best + (available - best) / columns;
        else
            width = need.least +
                    int(qint64(need.best - need.least) * (available - least) / std::max(1, best - least));
        used += width;
        if (header->sectionSize(c) != width)
            header->resizeSection(c, width);
        if (QTableWidgetItem* item = table->horizontalHeaderItem(c)) {
            const QString text = headerText(table, c);
            const QString shown = width >= need.best ? text
                                                     : wrapped(text.split(u' ', Qt::SkipEmptyParts), metrics,
                                                               width - need.padding);
            if (item->text() != shown)
                item->setText(shown);
        }
    }
    fitHeight(table); // a wrapped header is taller
}

QTableWidget* makeStageCellTable(int columns, QWidget* parent)
{
    auto* table = new StageCellTable(0, columns, parent);
    table->setSelectionMode(QAbstractItemView::NoSelection);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setTabKeyNavigation(false);
    table->setFocusPolicy(Qt::NoFocus);
    table->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    table->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    table->horizontalHeader()->setMinimumSectionSize(1);
    table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    return table;
}

void setBlockedIndex(QComboBox* box, int index)
{
    const QSignalBlocker blocker(box);
    box->setCurrentIndex(index);
}

} // namespace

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
    m_messages->setTextFormat(Qt::PlainText);
    m_messages->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    m_messages->setStyleSheet(QStringLiteral("QLabel { color: #b71c1c; }"));
    layout->addWidget(m_messages);
    layout->addStretch();
}

void ScenarioEditor::createRow(int row)
{
    StageRow r;
    r.massForm = new QComboBox;
    r.massForm->addItems({QString(), QString(), QString()});
    r.firstMass = makeNumberEdit(nullptr, cellDigits);
    r.secondMass = makeNumberEdit(nullptr, cellDigits);
    r.propulsion = new QComboBox;
    r.propulsion->addItems({QString(), QString(), QString()});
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
    const std::tuple<QLineEdit*, int, Slot> airCells[] = {
        {r.dragCoefficient, DragColumn, Slot::DragCoefficient},
        {r.referenceArea, ReferenceAreaColumn, Slot::ReferenceArea},
        {r.nozzleExitArea, NozzleExitAreaColumn, Slot::NozzleExitArea}};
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
    std::vector<QWidget*> chain{m_title,  m_payload,          m_launch, m_gravity, m_g0,
                                m_radius, m_dimensionlessBox, m_lambda, m_epsilon, m_isp};
    for (const StageRow& r : m_rows)
        chain.insert(chain.end(),
                     {r.massForm, r.firstMass, r.secondMass, r.propulsion, r.propulsionValue, r.massFlow});
    chain.insert(chain.end(), {m_add, m_remove, m_up, m_down, m_atmosphere, m_pitchOverBox, m_pitchTime,
                               m_pitchAngle, m_angleOfAttack});
    for (const StageRow& r : m_rows)
        chain.insert(chain.end(), {r.dragCoefficient, r.referenceArea, r.nozzleExitArea});
    for (const StageRow& r : m_rows)
        chain.insert(chain.end(), r.lift.begin(), r.lift.end());
    chain.push_back(m_derivedTable);
    for (std::size_t i = 1; i < chain.size(); ++i)
        setTabOrder(chain[i - 1], chain[i]);
}

// ---------------------------------------------------------------------------------------------------------
// From the document to the widgets

void ScenarioEditor::setFieldText(QLineEdit* edit, const std::optional<double>& value, bool force,
                                  int significant)
{
    // A text that already says the value stays as typed: no jump of the cursor, no rewriting of "0,50".
    double typed = 0.0;
    const bool parses = parseNumber(edit->text(), typed);
    if (!force) {
        if (!value && edit->text().trimmed().isEmpty())
            return;
        if (value && parses &&
            (typed == *value ||
             (significant > 0 && rounded(typed, significant) == rounded(*value, significant))))
            return;
    }
    const QString text = value ? inputText(*value, significant) : QString();
    if (edit->text() != text)
        edit->setText(text);
    m_parseErrors.remove(edit);
}

bool ScenarioEditor::fitsDimensionless(const Scenario& s) const
{
    if (s.stages.size() != 1 || s.launchMass || s.gravity != model::GravityModel::None)
        return false;
    const StageInput& in = s.stages[0];
    if (!in.stageMass || !in.structuralRatio || !in.isp || in.emptyMass || in.propellantMass ||
        in.ispSeconds || in.thrust || in.massFlow)
        return false;
    return std::abs(s.payloadMass + *in.stageMass - dimensionlessLaunchMass) <=
           1e-9 * dimensionlessLaunchMass;
}

void ScenarioEditor::refresh(bool force)
{
    const Scenario& s = m_document->scenario();
    m_updating = true;
    if (m_dimensionless && !fitsDimensionless(s)) {
        // Undo past the switch, or a file opened: the scenario is no longer the dimensionless one.
        m_dimensionless = false;
        m_dimensionlessBox->setChecked(false);
        Q_EMIT dimensionlessChanged(false);
    }
    m_dimensionlessBox->setChecked(m_dimensionless);
    m_dimensionlessGroup->setVisible(m_dimensionless);
    m_vehicleGroup->setVisible(!m_dimensionless);
    m_stageGroup->setVisible(!m_dimensionless);
    m_airGroup->setVisible(!m_dimensionless);

    // A textbook example's stored title shows in the language of the window; typed, it is the person's.
    if (const QString title = Report::scenarioTitle(s); force || m_title->text() != title) {
        m_title->setText(title);
        // A long title from a file reads from its beginning (setText leaves its end in view).
        if (!m_title->hasFocus())
            m_title->setCursorPosition(0);
    }
    setFieldText(m_payload, s.payloadMass, force);
    setFieldText(m_launch, s.launchMass, force);
    setFieldText(m_g0, s.g0, force);
    setFieldText(m_radius, s.earthRadius, force);
    setBlockedIndex(m_gravity, int(s.gravity));
    m_radius->setEnabled(s.gravity == model::GravityModel::InverseSquare);
    m_g0->setEnabled(s.gravity != model::GravityModel::None);

    setBlockedIndex(m_atmosphere, int(s.atmosphere));
    m_airNote->setVisible(s.atmosphere == model::AtmosphereModel::None);
    {
        const QSignalBlocker blocker(m_pitchOverBox);
        m_pitchOverBox->setChecked(s.pitchOver.has_value());
    }
    if (s.pitchOver) {
        m_lastPitchOver = *s.pitchOver;
        m_lastAngleOfAttack = s.angleOfAttackDeg;
    }
    // Switched off, the fields keep showing the turn that switching on would bring back.
    setFieldText(m_pitchTime, m_lastPitchOver.time, force || !s.pitchOver);
    setFieldText(m_pitchAngle, m_lastPitchOver.flightPathAngleDeg, force || !s.pitchOver);
    setFieldText(m_angleOfAttack, m_lastAngleOfAttack, force || !s.pitchOver);
    for (QLineEdit* edit : {m_pitchTime, m_pitchAngle, m_angleOfAttack})
        edit->setEnabled(s.pitchOver.has_value());
    if (!s.pitchOver) {
        setParseError(m_pitchTime, QStringLiteral("pitch_over.time"), false);
        setParseError(m_pitchAngle, QStringLiteral("pitch_over.flight_path_angle_deg"), false);
        setParseError(m_angleOfAttack, QStringLiteral("angle_of_attack_deg"), false);
    }

    if (m_dimensionless) {
        const StageInput& in = s.stages[0];
        const std::optional<double> payloadRatio =
            *in.stageMass != 0.0 ? std::optional<double>(s.payloadMass / *in.stageMass) : std::nullopt;
        setFieldText(m_lambda, payloadRatio, force, 12);
        setFieldText(m_epsilon, in.structuralRatio, force);
        setFieldText(m_isp, in.isp, force);
    }

    ensureRowCount(int(s.stages.size()));
    for (int row = 0; row < int(m_rows.size()); ++row)
        updateRow(row, force);
    m_remove->setEnabled(!s.stages.empty());
    const int selected = selectedStage();
    m_up->setEnabled(selected > 0);
    m_down->setEnabled(selected >= 0 && selected + 1 < int(s.stages.size()));
    m_add->setEnabled(int(s.stages.size()) < model::maxStages);
    // Their rows are as tall whatever the numbers: fitted when there are others (headers wrapped anew are
    // fitted by fitColumns).
    if (force || m_stageRowsFitted != int(m_rows.size())) {
        fitHeight(m_stageTable);
        fitHeight(m_airTable);
        fitHeight(m_liftTable);
        m_stageRowsFitted = int(m_rows.size());
    }
    m_updating = false;
}

void ScenarioEditor::updateRow(int row, bool force)
{
    StageRow& r = m_rows[std::size_t(row)];
    const StageInput& in = m_document->scenario().stages[std::size_t(row)];
    const MassForm form = massFormOf(in, r.form);
    const Propulsion propulsion = propulsionOf(in, r.propulsionKind);
    const bool changed = force || int(form) != r.shownForm || int(propulsion) != r.shownPropulsion;
    r.form = form;
    r.propulsionKind = propulsion;
    r.shownForm = int(form);
    r.shownPropulsion = int(propulsion);
    setBlockedIndex(r.massForm, int(form));
    setBlockedIndex(r.propulsion, int(propulsion));
    const auto keys = massKeys(form);
    setFieldText(r.firstMass, in.*stageMember(QLatin1String(keys.first)), changed);
    setFieldText(r.secondMass, in.*stageMember(QLatin1String(keys.second)), changed);
    setFieldText(r.propulsionValue, in.*stageMember(QLatin1String(propulsionKey(propulsion))), changed);
    setFieldText(r.massFlow, in.massFlow, force);
    setFieldText(r.referenceArea, in.referenceArea, force);
    setFieldText(r.nozzleExitArea, in.nozzleExitArea, force);
    for (std::size_t c = 0; c < r.lift.size(); ++c)
        setFieldText(r.lift[c], in.*stageMember(QLatin1String(liftKeys()[c])), force);
    // A C_D(M) table comes from the file and stays as it is: the cell says so and cannot be edited.
    const bool table = !in.dragTable.empty();
    if (table) {
        const QString text = tr("table (%n row(s))", nullptr, int(in.dragTable.size()));
        if (r.dragCoefficient->text() != text)
            r.dragCoefficient->setText(text);
        m_parseErrors.remove(r.dragCoefficient);
    } else {
        setFieldText(r.dragCoefficient, in.dragCoefficient, force || r.shownDragTable);
    }
    r.dragCoefficient->setReadOnly(table);
    if (force || table != r.shownDragTable) {
        const QString tip = table
                                ? tooltipForKey(QStringLiteral("drag_coefficient")) + QStringLiteral("\n\n") +
                                      tr("This stage's C_D is a table over the Mach number from the scenario "
                                         "file; it is kept as it is and edited in the file.")
                                : tooltipForKey(QStringLiteral("drag_coefficient"));
        m_baseToolTips[r.dragCoefficient] = tip;
        r.dragCoefficient->setToolTip(tip);
        r.shownDragTable = table;
    }
    if (force) {
        const std::pair<QLineEdit*, const char*> air[] = {{r.dragCoefficient, "drag_coefficient"},
                                                          {r.referenceArea, "reference_area"},
                                                          {r.nozzleExitArea, "nozzle_exit_area"}};
        for (const auto& [edit, key] : air) {
            const QString k = QLatin1String(key);
            if (edit != r.dragCoefficient) {
                m_baseToolTips[edit] = tooltipForKey(k);
                edit->setToolTip(tooltipForKey(k));
            }
            edit->setAccessibleName(accessibleNameForKey(k, row + 1));
            edit->setPlaceholderText(tr("none"));
        }
        for (std::size_t c = 0; c < r.lift.size(); ++c) {
            const QString k = QLatin1String(liftKeys()[c]);
            m_baseToolTips[r.lift[c]] = tooltipForKey(k);
            r.lift[c]->setToolTip(tooltipForKey(k));
            r.lift[c]->setAccessibleName(accessibleNameForKey(k, row + 1));
            r.lift[c]->setPlaceholderText(tr("none"));
        }
    }
    if (changed) {
        const QString keyList[] = {QLatin1String(keys.first), QLatin1String(keys.second),
                                   QLatin1String(propulsionKey(propulsion)), QStringLiteral("mass_flow")};
        QLineEdit* editList[] = {r.firstMass, r.secondMass, r.propulsionValue, r.massFlow};
        for (int k = 0; k < 4; ++k) {
            m_baseToolTips[editList[k]] = tooltipForKey(keyList[k]);
            editList[k]->setToolTip(tooltipForKey(keyList[k]));
            editList[k]->setAccessibleName(accessibleNameForKey(keyList[k], row + 1));
            editList[k]->setPlaceholderText(k == 3 ? tr("optional") : headerForKey(keyList[k]));
        }
    }
}

// ---------------------------------------------------------------------------------------------------------
// From the widgets to the document

void ScenarioEditor::setParseError(QWidget* widget, const QString& field, bool bad)
{
    const bool had = m_parseErrors.contains(widget);
    if (bad)
        m_parseErrors.insert(widget, field);
    else
        m_parseErrors.remove(widget);
    if (had != bad)
        updateMessages();
}

void ScenarioEditor::topFieldEdited(QLineEdit* edit, const QString& field, const QString& text)
{
    const bool optional = field == u"launch_mass" || field == u"angle_of_attack_deg";
    double value = 0.0;
    const bool empty = text.trimmed().isEmpty();
    if (empty ? !optional : !parseNumber(text, value)) {
        setParseError(edit, field, true);
        return;
    }
    setParseError(edit, field, false);
    const std::optional<double> v = empty ? std::nullopt : std::optional<double>(value);
    m_document->editField(
        field,
        [&](Scenario& s) {
            if (field == u"payload_mass")
                s.payloadMass = *v;
            else if (field == u"launch_mass")
                s.launchMass = v;
            else if (field == u"g0")
                s.g0 = *v;
            else if (field == u"earth_radius")
                s.earthRadius = *v;
            else if (field == u"pitch_over.time" && s.pitchOver)
                s.pitchOver->time = *v;
            else if (field == u"pitch_over.flight_path_angle_deg" && s.pitchOver)
                s.pitchOver->flightPathAngleDeg = *v;
            else if (field == u"angle_of_attack_deg" && s.pitchOver)
                s.angleOfAttackDeg = v;
        },
        tr("Edit %1").arg(Messages::fieldName(field)));
}

QString ScenarioEditor::stageKey(int row, Slot slot) const
{
    const StageRow& r = m_rows[std::size_t(row)];
    switch (slot) {
    case Slot::FirstMass:
        return QLatin1String(massKeys(r.form).first);
    case Slot::SecondMass:
        return QLatin1String(massKeys(r.form).second);
    case Slot::PropulsionValue:
        return QLatin1String(propulsionKey(r.propulsionKind));
    case Slot::MassFlow:
        return QStringLiteral("mass_flow");
    case Slot::DragCoefficient:
        return QStringLiteral("drag_coefficient");
    case Slot::ReferenceArea:
        return QStringLiteral("reference_area");
    case Slot::NozzleExitArea:
        return QStringLiteral("nozzle_exit_area");
    case Slot::Lift:
        break;
    }
    const int lift = int(slot) - int(Slot::Lift);
    if (lift >= 0 && lift < liftColumns)
        return QLatin1String(liftKeys()[std::size_t(lift)]);
    return {};
}

void ScenarioEditor::stageFieldEdited(int row, Slot slot, const QString& text)
{
    if (row >= int(m_rows.size()) || row >= int(m_document->scenario().stages.size()))
        return;
    const StageRow& r = m_rows[std::size_t(row)];
    QLineEdit* edit = slot == Slot::FirstMass         ? r.firstMass
                      : slot == Slot::SecondMass      ? r.secondMass
                      : slot == Slot::PropulsionValue ? r.propulsionValue
                      : slot == Slot::MassFlow        ? r.massFlow
                      : slot == Slot::DragCoefficient ? r.dragCoefficient
                      : slot == Slot::ReferenceArea   ? r.referenceArea
                      : slot == Slot::NozzleExitArea  ? r.nozzleExitArea
                                                      : r.lift[std::size_t(int(slot) - int(Slot::Lift))];
    if (edit->isReadOnly())
        return;
    const QString key = stageKey(row, slot);
    const QString field = fieldPath(row, key);
    double value = 0.0;
    const bool empty = text.trimmed().isEmpty();
    if (!empty && !parseNumber(text, value)) {
        setParseError(edit, field, true);
        return;
    }
    setParseError(edit, field, false);
    const std::optional<double> v = empty ? std::nullopt : std::optional<double>(value);
    const auto member = stageMember(key);
    m_document->editField(
        field, [&](Scenario& s) { s.stages[std::size_t(row)].*member = v; },
        tr("Edit %1").arg(Messages::fieldName(field)));
}

void ScenarioEditor::dimensionlessFieldEdited(const QString& field, const QString& text)
{
    QLineEdit* edit = field == u"payload_ratio" ? m_lambda : field.endsWith(u"isp") ? m_isp : m_epsilon;
    double value = 0.0;
    if (!parseNumber(text, value)) {
        setParseError(edit, field, true);
        return;
    }
    setParseError(edit, field, false);
    if (m_document->scenario().stages.size() != 1)
        return;
    const QString what = field == u"payload_ratio" ? tr("payload ratio λ") : Messages::fieldName(field);
    m_document->editField(
        field,
        [&](Scenario& s) {
            if (field == u"payload_ratio")
                setPayloadRatio(s, value);
            else if (field.endsWith(u"isp"))
                s.stages[0].isp = value;
            else
                s.stages[0].structuralRatio = value;
        },
        tr("Edit %1").arg(what));
}

void ScenarioEditor::massFormChosen(int row, int index)
{
    if (m_updating || row >= int(m_document->scenario().stages.size()))
        return;
    const auto form = MassForm(index);
    m_rows[std::size_t(row)].form = form;
    Scenario s = m_document->scenario();
    StageInput& in = s.stages[std::size_t(row)];
    const StageInput old = in;
    in.emptyMass = in.propellantMass = in.stageMass = in.structuralRatio = std::nullopt;
    if (form != MassForm::StageMassAndRatio)
        s.launchMass.reset(); // m0 goes only with a stage given by ε
    // The same stage in the new form, from the solved budget where there is one; otherwise keep what fits.
    const model::Solution& solution = m_document->solution();
    const bool known = solution.ok() && row < int(solution.stages.size());
    const auto keys = massKeys(form);
    for (const char* key : {keys.first, keys.second}) {
        const auto member = stageMember(QLatin1String(key));
        if (!known) {
            in.*member = old.*member;
            continue;
        }
        const model::StageResult& r = solution.stages[std::size_t(row)];
        const QLatin1String k(key);
        const double value = k == u"empty_mass"        ? r.budget.emptyMass
                             : k == u"propellant_mass" ? r.budget.propellantMass
                             : k == u"stage_mass"      ? r.ratios.stageMass
                                                       : r.ratios.structuralRatio;
        in.*member = rounded(value, 12);
    }
    m_document->setScenario(s, tr("Change how stage %1's mass is given").arg(row + 1));
    refresh();
}

void ScenarioEditor::propulsionChosen(int row, int index)
{
    if (m_updating || row >= int(m_document->scenario().stages.size()))
        return;
    const auto kind = Propulsion(index);
    m_rows[std::size_t(row)].propulsionKind = kind;
    Scenario s = m_document->scenario();
    StageInput& in = s.stages[std::size_t(row)];
    const model::Solution& solution = m_document->solution();
    const bool known = solution.ok() && row < int(solution.stages.size());
    std::optional<double> isp;
    std::optional<double> thrust;
    if (known) {
        isp = solution.stages[std::size_t(row)].isp;
        thrust = solution.stages[std::size_t(row)].thrust;
    } else if (in.isp) {
        isp = in.isp;
    } else if (in.ispSeconds) {
        isp = *in.ispSeconds * model::standardGravity; // a change of unit only, as the model does
    }
    in.isp = in.ispSeconds = in.thrust = std::nullopt;
    switch (kind) {
    case Propulsion::IspMetresPerSecond:
        if (isp)
            in.isp = rounded(*isp);
        break;
    case Propulsion::IspSeconds:
        if (isp)
            in.ispSeconds = rounded(*isp / model::standardGravity);
        break;
    case Propulsion::Thrust:
        if (thrust)
            in.thrust = rounded(*thrust);
        break;
    }
    m_document->setScenario(s, tr("Change how stage %1's propulsion is given").arg(row + 1));
    refresh();
}

void ScenarioEditor::gravityChosen(int index)
{
    if (m_updating)
        return;
    Scenario s = m_document->scenario();
    s.gravity = model::GravityModel(index);
    m_document->setScenario(s, tr("Change gravity model"));
}

void ScenarioEditor::atmosphereChosen(int index)
{
    if (m_updating)
        return;
    Scenario s = m_document->scenario();
    s.atmosphere = model::AtmosphereModel(index);
    m_document->setScenario(s, tr("Change atmosphere model"));
}

void ScenarioEditor::pitchOverToggled(bool on)
{
    if (m_updating)
        return;
    Scenario s = m_document->scenario();
    // The angle of attack goes with the turn (a vertical flight keeps α = 0) and comes back with it.
    if (on) {
        s.pitchOver = m_lastPitchOver;
        s.angleOfAttackDeg = m_lastAngleOfAttack;
    } else {
        s.pitchOver.reset();
        s.angleOfAttackDeg.reset();
    }
    m_document->setScenario(s, on ? tr("Switch the gravity turn on") : tr("Switch the gravity turn off"));
}

void ScenarioEditor::setDimensionless(bool on)
{
    if (on == m_dimensionless) {
        const QSignalBlocker blocker(m_dimensionlessBox);
        m_dimensionlessBox->setChecked(on);
        return;
    }
    m_dimensionless = on;
    if (on && !fitsDimensionless(m_document->scenario())) {
        // Start from the first stage's numbers, or from the point the book marks in Fig. 4-11.
        double payloadRatio = 0.05, structuralRatio = 0.1, isp = 3000.0;
        const model::Solution& solution = m_document->solution();
        if (solution.ok() && !solution.stages.empty()) {
            payloadRatio = rounded(solution.stages[0].ratios.payloadRatio, 6);
            structuralRatio = rounded(solution.stages[0].ratios.structuralRatio, 6);
            isp = rounded(solution.stages[0].isp, 6);
        }
        Scenario s = m_document->scenario();
        // Fig. 4-11 shows the ideal velocity: no gravity, no mass flow, one stage.
        s.gravity = model::GravityModel::None;
        s.launchMass.reset();
        s.pitchOver.reset();
        s.angleOfAttackDeg.reset();
        StageInput stage;
        stage.structuralRatio = structuralRatio;
        stage.isp = isp;
        s.stages = {stage};
        setPayloadRatio(s, payloadRatio);
        m_document->setScenario(s, tr("Dimensionless mode"));
    }
    refresh(true);
    Q_EMIT dimensionlessChanged(on);
}

// ---------------------------------------------------------------------------------------------------------
// Stages

int ScenarioEditor::selectedStage() const
{
    const auto rows = m_stageTable->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : rows.front().row();
}

void ScenarioEditor::selectStage(int row)
{
    // Not selectRow(): making a cell current gives its widget the focus, which would take it from the
    // button just pressed.
    if (row >= 0 && row < m_stageTable->rowCount())
        m_stageTable->selectionModel()->select(m_stageTable->model()->index(row, 0),
                                               QItemSelectionModel::ClearAndSelect |
                                                   QItemSelectionModel::Rows);
    else
        m_stageTable->clearSelection();
}

void ScenarioEditor::addStage()
{
    Scenario s = m_document->scenario();
    if (int(s.stages.size()) >= model::maxStages)
        return;
    const model::Solution& solution = m_document->solution();
    if (s.launchMass && s.stages.size() == 1) {
        // m0 goes only with one stage; the first stage keeps its solved mass instead.
        if (solution.ok() && !solution.stages.empty())
            s.stages[0].stageMass = rounded(solution.stages[0].ratios.stageMass, 12);
        s.launchMass.reset();
    }
    const StageInput stage =
        s.stages.empty() ? ScenarioDocument::defaultScenario().stages.front() : s.stages.back();
    s.stages.push_back(stage);
    m_document->setScenario(s, tr("Add stage"));
    selectStage(int(s.stages.size()) - 1);
}

void ScenarioEditor::removeStage()
{
    Scenario s = m_document->scenario();
    if (s.stages.empty())
        return;
    int row = selectedStage();
    if (row < 0 || row >= int(s.stages.size()))
        row = int(s.stages.size()) - 1;
    s.stages.erase(s.stages.begin() + row);
    // The row widgets stay where they are; the forms chosen for the stages above move down with them.
    for (int i = row; i + 1 < int(m_rows.size()); ++i) {
        m_rows[std::size_t(i)].form = m_rows[std::size_t(i + 1)].form;
        m_rows[std::size_t(i)].propulsionKind = m_rows[std::size_t(i + 1)].propulsionKind;
    }
    m_document->setScenario(s, tr("Remove stage %1").arg(row + 1));
    selectStage(std::min(row, int(s.stages.size()) - 1));
}

void ScenarioEditor::moveStageUp()
{
    Scenario s = m_document->scenario();
    const int row = selectedStage();
    if (row <= 0 || row >= int(s.stages.size()))
        return;
    std::swap(s.stages[std::size_t(row)], s.stages[std::size_t(row - 1)]);
    std::swap(m_rows[std::size_t(row)].form, m_rows[std::size_t(row - 1)].form);
    std::swap(m_rows[std::size_t(row)].propulsionKind, m_rows[std::size_t(row - 1)].propulsionKind);
    m_document->setScenario(s, tr("Move stage %1 down the stack").arg(row + 1));
    selectStage(row - 1);
}

void ScenarioEditor::moveStageDown()
{
    Scenario s = m_document->scenario();
    const int row = selectedStage();
    if (row < 0 || row + 1 >= int(s.stages.size()))
        return;
    std::swap(s.stages[std::size_t(row)], s.stages[std::size_t(row + 1)]);
    std::swap(m_rows[std::size_t(row)].form, m_rows[std::size_t(row + 1)].form);
    std::swap(m_rows[std::size_t(row)].propulsionKind, m_rows[std::size_t(row + 1)].propulsionKind);
    m_document->setScenario(s, tr("Move stage %1 up the stack").arg(row + 1));
    selectStage(row + 1);
}

// ---------------------------------------------------------------------------------------------------------
// Derived numbers and messages

void ScenarioEditor::updateDerived()
{
    const model::Solution& current = m_document->solution();
    const bool stale = !current.ok();
    const model::Solution* shown =
        stale ? (m_document->hasValidSolution() ? &m_document->lastValidSolution() : nullptr) : &current;
    m_staleLabel->setVisible(stale);
    m_staleLabel->setText(shown ? tr("The input has errors: these numbers belong to the last valid input.")
                                : tr("The input has errors: nothing to show yet."));
    // The apogee is the primary model's: the energy method (4.110) of the closed form, or the numerical
    // flight's, integrated from (4.55, 4.56); the row says which.
    const bool numerical = shown && shown->primaryModel == model::FlightModel::Numerical;
    if (QTableWidgetItem* apogee = m_derivedTable->verticalHeaderItem(ApogeeRow)) {
        const QString name =
            derivedRowName(m_derivedTable, numerical ? tr("apogee h_max (m), numerical flight (4.55, 4.56)")
                                                     : tr("apogee h_max (m), (4.110)"));
        if (apogee->text() != name) {
            apogee->setText(name);
            m_derivedTable->setProperty("ascentSized", QVariant()); // its row may take another line
        }
    }
    const int columns = 1 + (shown ? int(shown->stages.size()) : 0);
    m_derivedTable->setColumnCount(columns);
    QStringList headers{tr("Vehicle")};
    for (int i = 1; i < columns; ++i)
        headers << tr("Stage %1").arg(i);
    m_derivedTable->setHorizontalHeaderLabels(headers);

    // The texts are collected first and written only where they changed, then the table is sized once.
    std::vector<QString> texts(std::size_t(derivedRows * columns));
    auto put = [&](int row, int column, const std::optional<double>& value, int decimals) {
        texts[std::size_t(row * columns + column)] = value ? formatNumber(*value, decimals) : QString();
    };
    // A new cell, another font or new row names change the table's shape: its rows are fitted again. New
    // numbers change at most the widths of the columns: sized again where a column's widest number is
    // another width (fitting the rows measured every row name and cell, 0.3 ms of each edit).
    bool reshaped =
        m_derivedTable->property("ascentSized").isNull() || m_derivedWidths.size() != std::size_t(columns);
    auto apply = [&] {
        const QBrush brush = stale ? palette().brush(QPalette::Disabled, QPalette::Text)
                                   : palette().brush(QPalette::Active, QPalette::Text);
        for (int row = 0; row < derivedRows; ++row)
            for (int column = 0; column < columns; ++column) {
                auto* item = m_derivedTable->item(row, column);
                if (!item) {
                    item = new QTableWidgetItem;
                    item->setFlags(Qt::ItemIsEnabled);
                    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                    m_derivedTable->setItem(row, column, item);
                    reshaped = true;
                }
                const QString& text = texts[std::size_t(row * columns + column)];
                if (item->text() != text)
                    item->setText(text);
                if (item->font().italic() != stale) {
                    QFont font = item->font();
                    font.setItalic(stale);
                    item->setFont(font);
                    item->setForeground(brush);
                    reshaped = true;
                }
            }
        QFont font = m_derivedTable->font();
        font.setItalic(stale);
        const QFontMetricsF metrics(font);
        std::vector<double> widths(std::size_t(columns), 0.0);
        for (int row = 0; row < derivedRows; ++row)
            for (int column = 0; column < columns; ++column) {
                double& widest = widths[std::size_t(column)];
                widest =
                    std::max(widest, metrics.horizontalAdvance(texts[std::size_t(row * columns + column)]));
            }
        if (reshaped || widths != m_derivedWidths)
            m_derivedTable->resizeColumnsToContents();
        m_derivedWidths = std::move(widths);
        if (reshaped) {
            m_derivedTable->setProperty("ascentSized", true);
            fitHeight(m_derivedTable);
        }
    };
    if (!shown) {
        apply();
        return;
    }
    const model::Solution& s = *shown;
    put(LaunchMassRow, 0, s.launchMass, 1);
    put(BurnoutMassRow, 0, s.finalMass, 1);
    put(PayloadMassRow, 0, s.vehicle.payloadMass, 1);
    put(BurnTimeRow, 0, s.burnoutTime, 3);
    put(IdealVelocityRow, 0, s.idealVelocity, 2);
    put(BurnoutVelocityRow, 0, s.burnoutVelocity, 2);
    put(BurnoutAltitudeRow, 0, s.burnoutAltitude, 1);
    put(ApogeeRow, 0, s.apogeeAltitude, 1);
    put(ApogeeTimeRow, 0, s.apogeeTime, 2);
    for (int i = 0; i < int(s.stages.size()); ++i) {
        const model::StageResult& r = s.stages[std::size_t(i)];
        const int c = i + 1;
        put(LaunchMassRow, c, r.ratios.launchMass, 1);
        put(BurnoutMassRow, c, r.ratios.burnoutMass, 1);
        put(PayloadMassRow, c, r.budget.payloadMass, 1);
        put(MassRatioRow, c, r.ratios.massRatio, 5);
        put(PayloadRatioRow, c, r.ratios.payloadRatio, 5);
        put(StructuralRatioRow, c, r.ratios.structuralRatio, 5);
        put(EmptyFractionRow, c, r.ratios.emptyFraction, 5);
        put(PropellantFractionRow, c, r.ratios.propellantFraction, 5);
        put(PayloadFractionRow, c, r.ratios.payloadFraction, 5);
        // The check of (4.74) is shown, not relied on: the three fractions the model gives, added up.
        put(ExistenceRow, c, r.ratios.emptyFraction + r.ratios.propellantFraction + r.ratios.payloadFraction,
            6);
        put(IspRow, c, r.isp, 1);
        put(IspSecondsRow, c, r.isp / model::standardGravity, 2);
        put(ThrustRow, c, r.thrust, 0);
        put(BurnTimeRow, c, r.burnTime, 3);
        put(ThrustToWeightRow, c, r.thrustToWeight, 3);
        put(IdealVelocityRow, c, r.idealVelocity, 2);
        put(BurnoutVelocityRow, c, r.burnoutVelocity, 2);
        put(BurnoutAltitudeRow, c, r.burnoutAltitude, 1);
    }
    apply();
}

void ScenarioEditor::markInvalid(QWidget* widget, const QString& message)
{
    if (!widget)
        return;
    if (!widget->property(invalidProperty).toBool()) {
        widget->setProperty(invalidProperty, true);
        const char* type = qobject_cast<QComboBox*>(widget)   ? "QComboBox"
                           : qobject_cast<QCheckBox*>(widget) ? "QCheckBox"
                                                              : "QLineEdit";
        widget->setStyleSheet(
            QStringLiteral("%1 { border: 2px solid #c62828; background-color: #fdecea; color: #000000; }")
                .arg(QLatin1String(type)));
        m_marked.emplace_back(widget);
    }
    const QString base = m_baseToolTips.value(widget, widget->toolTip());
    widget->setToolTip(base.isEmpty() ? message : base + QStringLiteral("\n\n") + message);
    widget->setAccessibleDescription(message);
}

void ScenarioEditor::updateMessages()
{
    for (const QPointer<QWidget>& w : m_marked) {
        if (!w)
            continue;
        w->setProperty(invalidProperty, false);
        w->setStyleSheet(QString());
        w->setToolTip(m_baseToolTips.value(w.data()));
        w->setAccessibleDescription(QString());
    }
    m_marked.clear();

    QStringList lines;
    for (auto it = m_parseErrors.constBegin(); it != m_parseErrors.constEnd(); ++it) {
        const QString field = it.value();
        const QString name = field == u"payload_ratio" ? tr("payload ratio λ") : Messages::fieldName(field);
        const auto* edit = qobject_cast<const QLineEdit*>(it.key());
        const QString message = edit && edit->text().trimmed().isEmpty()
                                    ? tr("%1 (%2): needs a number").arg(field, name)
                                    : tr("%1 (%2): is not a number").arg(field, name);
        lines << message;
        markInvalid(it.key(), message);
    }
    const model::Solution& s = m_document->solution();
    for (const model::Issue& issue : s.errors) {
        const QString message = Messages::describe(issue);
        lines << message;
        markInvalid(fieldWidget(QString::fromStdString(issue.field)), message);
    }
    QStringList warnings;
    for (const model::Issue& issue : s.warnings)
        warnings << Messages::describe(issue);
    m_messages->setText((lines + warnings).join(QLatin1Char('\n')));
    m_messages->setVisible(!lines.isEmpty() || !warnings.isEmpty());
    m_messages->setAccessibleName(tr("Messages about the input"));
    Q_EMIT statusMessage(lines.isEmpty() ? QString() : lines.front());
}

QString ScenarioEditor::messageText() const
{
    return m_messages->text();
}

bool ScenarioEditor::isMarkedInvalid(const QWidget* widget)
{
    return widget && widget->property(invalidProperty).toBool();
}

QComboBox* ScenarioEditor::massFormBox(int stage) const
{
    return stage >= 0 && stage < int(m_rows.size()) ? m_rows[std::size_t(stage)].massForm : nullptr;
}

QComboBox* ScenarioEditor::propulsionBox(int stage) const
{
    return stage >= 0 && stage < int(m_rows.size()) ? m_rows[std::size_t(stage)].propulsion : nullptr;
}

QWidget* ScenarioEditor::fieldWidget(const QString& field) const
{
    if (m_dimensionless) {
        if (field == u"payload_ratio" || field == u"payload_mass" || field == u"launch_mass" ||
            field == u"stages[0].stage_mass")
            return m_lambda;
        if (field == u"stages[0].structural_ratio")
            return m_epsilon;
        if (field == u"stages[0].isp")
            return m_isp;
        return nullptr;
    }
    if (field == u"title")
        return m_title;
    if (field == u"payload_mass")
        return m_payload;
    if (field == u"launch_mass")
        return m_launch;
    if (field == u"gravity")
        return m_gravity;
    if (field == u"g0")
        return m_g0;
    if (field == u"earth_radius")
        return m_radius;
    if (field == u"atmosphere")
        return m_atmosphere;
    if (field == u"pitch_over")
        return m_pitchOverBox;
    if (field == u"pitch_over.time")
        return m_pitchTime;
    if (field == u"pitch_over.flight_path_angle_deg")
        return m_pitchAngle;
    if (field == u"angle_of_attack_deg")
        return m_angleOfAttack;
    static const QRegularExpression stagePath(QStringLiteral(R"(^stages\[(\d+)\](?:\.([a-z_0-9]+))?)"));
    const auto m = stagePath.match(field);
    if (!m.hasMatch())
        return nullptr;
    const int row = m.captured(1).toInt();
    if (row >= int(m_rows.size()))
        return nullptr;
    const StageRow& r = m_rows[std::size_t(row)];
    const QString key = m.captured(2);
    const auto keys = massKeys(r.form);
    if (key == QLatin1String(keys.first))
        return r.firstMass;
    if (key == QLatin1String(keys.second))
        return r.secondMass;
    if (key == QLatin1String(propulsionKey(r.propulsionKind)))
        return r.propulsionValue;
    if (key == u"mass_flow")
        return r.massFlow;
    if (key == u"drag_coefficient") // the number, or a row of the table: "drag_coefficient[2][1]"
        return r.dragCoefficient;
    if (key == u"reference_area")
        return r.referenceArea;
    if (key == u"nozzle_exit_area")
        return r.nozzleExitArea;
    for (std::size_t c = 0; c < r.lift.size(); ++c)
        if (key == QLatin1String(liftKeys()[c]))
            return r.lift[c];
    if (isPropulsionKey(key))
        return r.propulsion;
    if (key.isEmpty() || isMassKey(key))
        return r.massForm;
    return nullptr;
}

QLineEdit* ScenarioEditor::fieldEdit(const QString& field) const
{
    return qobject_cast<QLineEdit*>(fieldWidget(field));
}

// ---------------------------------------------------------------------------------------------------------
// Words

QString ScenarioEditor::headerForKey(const QString& key) const
{
    if (key == u"empty_mass")
        return tr("m_E (kg)");
    if (key == u"propellant_mass")
        return tr("m_P (kg)");
    if (key == u"stage_mass")
        return tr("m_i (kg)");
    if (key == u"structural_ratio")
        return tr("ε");
    if (key == u"isp")
        return tr("I_sp (m/s)");
    if (key == u"isp_seconds")
        return tr("I_sp (s)");
    if (key == u"thrust")
        return tr("F (N)");
    if (key == u"mass_flow")
        return tr("ṁ_P (kg/s)");
    if (key == u"drag_coefficient")
        return tr("C_D");
    if (key == u"reference_area")
        return tr("S (m²)");
    if (key == u"nozzle_exit_area")
        return tr("S_e (m²)");
    if (key == u"induced_drag_factor")
        return tr("k");
    if (key == u"optimal_lift_coefficient")
        return tr("C_L*");
    if (key == u"lift_curve_slope")
        return tr("C_L^α (1/rad)");
    if (key == u"hypersonic_lift_constant")
        return tr("A (M ≥ 5)");
    if (key == u"hypersonic_drag_constant")
        return tr("B (M ≥ 5)");
    return key;
}

QString ScenarioEditor::tooltipForKey(const QString& key) const
{
    if (key == u"empty_mass")
        return tr("Empty mass m_E of the stage in kg: structure, tanks and engines, (4.73)");
    if (key == u"propellant_mass")
        return tr("Propellant mass m_P of the stage in kg, (4.73)");
    if (key == u"stage_mass")
        return tr("Stage mass m_i = m_E + m_P in kg, without what the stage carries, (4.88)");
    if (key == u"structural_ratio")
        return tr("Structural ratio ε = m_E / (m_E + m_P), between 0 and 1, (4.82)");
    if (key == u"isp")
        return tr("Specific impulse I_sp = W_ef in m/s, the effective exhaust velocity, (4.66)");
    if (key == u"isp_seconds")
        return tr("Specific impulse I_sp in seconds: I_sp [s] = I_sp [m/s] / g_0");
    if (key == u"thrust")
        return tr("Thrust F in N; with the mass flow it gives I_sp = F / ṁ_P, (4.65)");
    if (key == u"mass_flow")
        return tr(
            "Propellant mass flow ṁ_P in kg/s; it gives the burn time t_f = m_P / ṁ_P, (4.99). Leave it "
            "empty for the ideal velocity only.");
    if (key == u"drag_coefficient")
        return tr(
            "Drag coefficient C_D of the stage, dimensionless: the drag D = C_D · ½ ρ V² S, (4.28). With the "
            "reference area and the US 1976 atmosphere it slows the numerical flight; empty for no drag.");
    if (key == u"reference_area")
        return tr("Reference area S of the stage in m², the area C_D refers to (usually the cross-section), "
                  "(4.28); empty for no drag");
    if (key == u"nozzle_exit_area")
        return tr(
            "Nozzle exit area S_e of the stage in m²: with the US 1976 atmosphere the thrust grows with "
            "altitude, F = F_0 + S_e (p_0 − p_a), (4.23–4.25), and the thrust or I_sp given is the "
            "sea-level one; empty for a thrust that does not depend on altitude");
    if (key == u"induced_drag_factor")
        return tr(
            "Induced-drag factor k of the stage's analytic polar C_D = C_D0 + k C_L², (4.35), 0 or more; "
            "the stage's C_D is then C_D0. Give k or C_L*, not both; empty for no polar.");
    if (key == u"optimal_lift_coefficient")
        return tr("Lift coefficient C_L* of maximum lift-to-drag ratio, greater than 0: the polar's k = "
                  "C_D0 / C_L*², (4.38, 4.39). Give C_L* or k, not both; empty for no polar.");
    if (key == u"lift_curve_slope")
        return tr("Lift-curve slope C_L^α of the stage in 1/rad: C_L = C_L^α · α below Mach 5, and the lift "
                  "L = C_L · ½ ρ V² S, (4.27). Needs k or C_L*; empty for no lift.");
    if (key == u"hypersonic_lift_constant")
        return tr("Hypersonic lift constant A: from Mach 5 on, C_L = A sin²α cos²α, (4.45). Goes with B; "
                  "empty for the polar at every speed.");
    if (key == u"hypersonic_drag_constant")
        return tr("Hypersonic drag constant B: from Mach 5 on, C_D = C_D0 + B |sin α|³, (4.46). Goes with A; "
                  "empty for the polar at every speed.");
    return {};
}

QString ScenarioEditor::accessibleNameForKey(const QString& key, int stage) const
{
    QString name;
    if (key == u"empty_mass")
        name = tr("empty mass m_E in kilograms");
    else if (key == u"propellant_mass")
        name = tr("propellant mass m_P in kilograms");
    else if (key == u"stage_mass")
        name = tr("stage mass m_i in kilograms");
    else if (key == u"structural_ratio")
        name = tr("structural ratio ε");
    else if (key == u"isp")
        name = tr("specific impulse I_sp in metres per second");
    else if (key == u"isp_seconds")
        name = tr("specific impulse I_sp in seconds");
    else if (key == u"thrust")
        name = tr("thrust F in newtons");
    else if (key == u"mass_flow")
        name = tr("propellant mass flow ṁ_P in kilograms per second");
    else if (key == u"drag_coefficient")
        name = tr("drag coefficient C_D");
    else if (key == u"reference_area")
        name = tr("reference area S in square metres");
    else if (key == u"nozzle_exit_area")
        name = tr("nozzle exit area S_e in square metres");
    else if (key == u"induced_drag_factor")
        name = tr("induced-drag factor k");
    else if (key == u"optimal_lift_coefficient")
        name = tr("lift coefficient of maximum lift-to-drag ratio C_L*");
    else if (key == u"lift_curve_slope")
        name = tr("lift-curve slope C_L^α in 1/rad");
    else if (key == u"hypersonic_lift_constant")
        name = tr("hypersonic lift constant A");
    else if (key == u"hypersonic_drag_constant")
        name = tr("hypersonic drag constant B");
    return tr("Stage %1: %2").arg(stage).arg(name);
}

void ScenarioEditor::retranslateUi()
{
    auto describe = [this](QWidget* w, const QString& accessible, const QString& tip) {
        w->setAccessibleName(accessible);
        w->setToolTip(tip);
        m_baseToolTips[w] = tip;
    };
    m_vehicleGroup->setTitle(tr("Vehicle"));
    m_titleLabel->setText(tr("&Title"));
    describe(m_title, tr("Title"), tr("Title of the scenario, shown in reports"));
    m_payloadLabel->setText(tr("&Payload mass m_PL (kg)"));
    describe(m_payload, tr("Payload mass m_PL in kilograms"),
             tr("Payload mass m_PL in kg: what the last stage carries, (4.73)"));
    m_launchLabel->setText(tr("&Launch mass m_0 (kg)"));
    describe(m_launch, tr("Launch mass m_0 in kilograms, optional"),
             tr("Launch mass m_0 = m_E + m_P + m_PL in kg, (4.73). Only for a single stage given by its "
                "structural "
                "ratio ε (as in Example 4.1); leave it empty otherwise."));
    m_launch->setPlaceholderText(tr("optional"));
    m_gravityLabel->setText(tr("&Gravity"));
    describe(m_gravity, tr("Gravity model"),
             tr("Gravity model: none (ideal velocity only, as in Example 4.3), constant g = g_0 (the book's "
                "vertical "
                "ascent, 4.96), or inverse square g = g_0 (r_z / (r_z + h))²"));
    m_gravity->setItemText(0, tr("none"));
    m_gravity->setItemText(1, tr("constant g_0"));
    m_gravity->setItemText(2, tr("inverse square"));
    m_g0Label->setText(tr("&Standard gravity g_0 (m/s²)"));
    describe(m_g0, tr("Standard gravity g_0 in metres per second squared"),
             tr("Standard gravity g_0 in m/s², 9.80665 m/s² at sea level, (4.96)"));
    m_radiusLabel->setText(tr("Earth &radius r_z (m)"));
    describe(m_radius, tr("Earth radius r_z in metres"),
             tr("Earth radius r_z in m, used by inverse-square gravity, (4.57)"));

    m_dimensionlessBox->setText(tr("&Dimensionless: λ, ε and I_sp only (Fig. 4-11)"));
    describe(m_dimensionlessBox, tr("Dimensionless mode"),
             tr("One stage given by its payload ratio λ, structural ratio ε and specific impulse I_sp, as in "
                "Fig. 4-11: V_f = I_sp ln((1 + λ) / (ε + λ)), (4.87)"));
    m_dimensionlessGroup->setTitle(tr("Dimensionless rocket"));
    m_lambdaLabel->setText(tr("Payload ratio &λ"));
    describe(m_lambda, tr("Payload ratio λ"), tr("Payload ratio λ = m_PL / (m_E + m_P), (4.78)"));
    m_epsilonLabel->setText(tr("Structural ratio &ε"));
    describe(m_epsilon, tr("Structural ratio ε"), tooltipForKey(QStringLiteral("structural_ratio")));
    m_ispLabel->setText(tr("Specific impulse &I_sp (m/s)"));
    describe(m_isp, tr("Specific impulse I_sp in metres per second"), tooltipForKey(QStringLiteral("isp")));

    m_stageGroup->setTitle(tr("Stages, from the first (lowest) up"));
    m_stageTable->setHorizontalHeaderLabels({tr("Mass given as"), tr("m_E or m_i (kg)"), tr("m_P (kg) or ε"),
                                             tr("Propulsion"), tr("I_sp or F"), tr("ṁ_P (kg/s)")});
    m_stageTable->setAccessibleName(tr("Stages"));
    const QString massFormTip =
        tr("How the stage's mass is given: empty and propellant mass (m_E, m_P), stage mass and "
           "structural "
           "ratio (m_i, ε = m_E / m_i, 4.82), or stage mass and propellant mass");
    const QString propulsionTip =
        tr("How the stage's propulsion is given: specific impulse I_sp in m/s (= W_ef, 4.66), in seconds "
           "(I_sp / g_0), or thrust F, which needs the mass flow (I_sp = F / ṁ_P, 4.65)");
    QStringList rowNames;
    for (int row = 0; row < int(m_rows.size()); ++row) {
        rowNames << QString::number(row + 1);
        const StageRow& r = m_rows[std::size_t(row)];
        r.massForm->setItemText(int(MassForm::EmptyAndPropellant), tr("m_E, m_P"));
        r.massForm->setItemText(int(MassForm::StageMassAndRatio), tr("m_i, ε"));
        r.massForm->setItemText(int(MassForm::StageMassAndPropellant), tr("m_i, m_P"));
        describe(r.massForm, tr("Stage %1: how the mass is given").arg(row + 1), massFormTip);
        r.propulsion->setItemText(int(Propulsion::IspMetresPerSecond), tr("I_sp (m/s)"));
        r.propulsion->setItemText(int(Propulsion::IspSeconds), tr("I_sp (s)"));
        r.propulsion->setItemText(int(Propulsion::Thrust), tr("F (N)"));
        describe(r.propulsion, tr("Stage %1: how the propulsion is given").arg(row + 1), propulsionTip);
    }
    // A narrow column wraps its header (fitColumns): the tooltip has the whole text and what it means.
    auto describeHeaders = [this](QTableWidget* table, const std::vector<QStringList>& keysOrTips) {
        for (int c = 0; c < table->columnCount() && c < int(keysOrTips.size()); ++c)
            if (QTableWidgetItem* item = table->horizontalHeaderItem(c)) {
                QStringList tips;
                for (const QString& k : keysOrTips[std::size_t(c)])
                    tips << (stageMember(k) ? tooltipForKey(k) : k);
                item->setData(headerTextRole, item->text());
                item->setToolTip(item->text() + QStringLiteral("\n\n") + tips.join(u'\n'));
            }
    };
    describeHeaders(m_stageTable,
                    {{massFormTip},
                     {QStringLiteral("empty_mass"), QStringLiteral("stage_mass")},
                     {QStringLiteral("propellant_mass"), QStringLiteral("structural_ratio")},
                     {propulsionTip},
                     {QStringLiteral("isp"), QStringLiteral("isp_seconds"), QStringLiteral("thrust")},
                     {QStringLiteral("mass_flow")}});
    m_stageTable->setVerticalHeaderLabels(rowNames);
    m_add->setText(tr("&Add stage"));
    describe(m_add, tr("Add stage"), tr("Adds a stage on top, a copy of the highest one"));
    m_remove->setText(tr("Re&move stage"));
    describe(m_remove, tr("Remove stage"),
             tr("Removes the selected stage (the highest where none is selected)"));
    m_up->setText(tr("Move do&wn the stack"));
    describe(m_up, tr("Move stage down the stack"),
             tr("Moves the selected stage one place lower: it fires one stage earlier"));
    m_down->setText(tr("Move &up the stack"));
    describe(m_down, tr("Move stage up the stack"),
             tr("Moves the selected stage one place higher: it fires one stage later"));

    m_airGroup->setTitle(tr("Air, drag and gravity turn (numerical flight)"));
    m_atmosphereLabel->setText(tr("A&tmosphere"));
    describe(
        m_atmosphere, tr("Atmosphere model"),
        tr("Atmosphere model: none (vacuum, as the closed forms assume) or the US Standard Atmosphere 1976 "
           "up to 86 km, whose density, pressure and speed of sound give the drag (4.28), the altitude "
           "thrust (4.23) and the Mach number (4.30)"));
    m_atmosphere->setItemText(int(model::AtmosphereModel::None), tr("none (vacuum)"));
    m_atmosphere->setItemText(int(model::AtmosphereModel::Us1976), tr("US Standard Atmosphere 1976"));
    m_airNote->setText(
        tr("Without an atmosphere model the drag coefficients, reference areas and nozzle exit "
           "areas below have no effect."));
    m_pitchOverBox->setText(tr("Gravity &turn (pitch-over)"));
    describe(m_pitchOverBox, tr("Gravity turn"),
             tr("Gravity turn: vertical until the pitch-over time, then the flight-path angle γ is set and "
                "follows (4.56), with the thrust along the body at the angle of attack α to the velocity "
                "(α_F = α). Off: a vertical flight."));
    m_pitchTimeLabel->setText(tr("Pitch-over time t (s)"));
    describe(m_pitchTime, tr("Pitch-over time t in seconds"),
             tr("Pitch-over time t in s since lift-off: the flight is vertical until then"));
    m_pitchAngleLabel->setText(tr("Angle γ after the pitch-over (°)"));
    describe(m_pitchAngle, tr("Flight-path angle γ after the pitch-over in degrees"),
             tr("Flight-path angle γ in degrees set at the pitch-over, above 0 and at most 90 (90: the "
                "flight stays "
                "vertical), (4.56)"));
    m_angleOfAttackLabel->setText(tr("Angle of attack α (°)"));
    describe(m_angleOfAttack, tr("Angle of attack α after the pitch-over in degrees, optional"),
             tr("Angle of attack α in degrees, from −90 to 90, held from the pitch-over on between the body "
                "axis (and the thrust, α_F = α) and the velocity: F cos α in (4.55), F sin α and the lift L "
                "in (4.56), F (1 − cos α) lost to steering. Empty or 0: the thrust along the velocity."));
    m_angleOfAttack->setPlaceholderText(tr("0"));
    m_liftTableLabel->setText(
        tr("Lift of each stage: the analytic polar (4.35–4.39), the lift-curve slope and "
           "the hypersonic forms (4.45, 4.46); they act with the atmosphere and an angle "
           "of attack:"));
    {
        QStringList headers;
        for (const char* key : liftKeys())
            headers << headerForKey(QLatin1String(key));
        m_liftTable->setHorizontalHeaderLabels(headers);
    }
    m_liftTable->setAccessibleName(tr("Lift of the stages"));
    m_airTableLabel->setText(tr("Drag and nozzle of each stage; the drag of the stack is that of its lowest "
                                "stage:"));
    m_airTable->setHorizontalHeaderLabels({headerForKey(QStringLiteral("drag_coefficient")),
                                           headerForKey(QStringLiteral("reference_area")),
                                           headerForKey(QStringLiteral("nozzle_exit_area"))});
    m_airTable->setAccessibleName(tr("Drag and nozzle of the stages"));
    QStringList airRowNames;
    for (int row = 0; row < int(m_rows.size()); ++row)
        airRowNames << QString::number(row + 1);
    m_airTable->setVerticalHeaderLabels(airRowNames);
    m_liftTable->setVerticalHeaderLabels(airRowNames);
    std::vector<QStringList> liftTips;
    for (const char* key : liftKeys())
        liftTips.push_back({QLatin1String(key)});
    describeHeaders(m_liftTable, liftTips);
    describeHeaders(m_airTable, {{QStringLiteral("drag_coefficient")},
                                 {QStringLiteral("reference_area")},
                                 {QStringLiteral("nozzle_exit_area")}});
    for (QTableWidget* table : {m_stageTable, m_airTable, m_liftTable})
        fitColumns(table);
    placeStageButtons();

    m_derivedGroup->setTitle(tr("Derived from the input"));
    m_derivedTable->setAccessibleName(tr("Numbers derived from the input"));
    m_derivedTable->setToolTip(tr("Computed by the model from the input; read-only"));
    const std::pair<DerivedRow, QString> rows[] = {
        {LaunchMassRow, tr("launch mass m_0 (kg), (4.73)")},
        {BurnoutMassRow, tr("burnout mass m_f (kg)")},
        {PayloadMassRow, tr("payload m_PL (kg), (4.88)")},
        {MassRatioRow, tr("mass ratio μ = m_0 / m_f, (4.76)")},
        {PayloadRatioRow, tr("payload ratio λ, (4.78)")},
        {StructuralRatioRow, tr("structural ratio ε, (4.82)")},
        {EmptyFractionRow, tr("dimensionless empty mass m_E / m_0, (4.75)")},
        {PropellantFractionRow, tr("dimensionless propellant mass m_P / m_0")},
        {PayloadFractionRow, tr("dimensionless payload m_PL / m_0")},
        {ExistenceRow, tr("existence check: their sum is 1, (4.74)")},
        {IspRow, tr("specific impulse I_sp (m/s)")},
        {IspSecondsRow, tr("specific impulse I_sp (s)")},
        {ThrustRow, tr("thrust F (N), (4.65)")},
        {BurnTimeRow, tr("burn time t_f (s), (4.99)")},
        {ThrustToWeightRow, tr("thrust-to-weight F / (m_0 g_0)")},
        {IdealVelocityRow, tr("ideal velocity ΔV (m/s), (4.8, 4.13)")},
        {BurnoutVelocityRow, tr("burnout velocity V_f (m/s)")},
        {BurnoutAltitudeRow, tr("burnout altitude h_f (m)")},
        {ApogeeRow, tr("apogee h_max (m), (4.110)")},
        {ApogeeTimeRow, tr("time of apogee t_max (s)")},
    };
    QStringList derivedNames;
    for (const auto& [row, name] : rows)
        derivedNames << derivedRowName(m_derivedTable, name);
    m_derivedTable->setVerticalHeaderLabels(derivedNames);
    m_derivedTable->setProperty("ascentSized", QVariant()); // the rows fitted to the names again

    for (int row = 0; row < int(m_rows.size()); ++row)
        updateRow(row, true);
}

void ScenarioEditor::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        const bool wasUpdating = m_updating;
        m_updating = true;
        refresh(true); // numbers in the new language's format
        m_updating = wasUpdating;
        updateDerived();
        updateMessages();
    } else if ((event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange) &&
               m_derivedTable) {
        // Every table's rows and columns fitted again, in the new font.
        m_derivedTable->setProperty("ascentSized", QVariant());
        updateDerived();
        for (QTableWidget* table : {m_stageTable, m_airTable, m_liftTable})
            fitColumns(table);
    }
    QWidget::changeEvent(event);
}

const std::array<const char*, 5>& ScenarioEditor::liftKeys()
{
    static const std::array<const char*, liftColumns> keys{"induced_drag_factor", "optimal_lift_coefficient",
                                                           "lift_curve_slope", "hypersonic_lift_constant",
                                                           "hypersonic_drag_constant"};
    return keys;
}

bool ScenarioEditor::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::Resize && watched == m_scroll->viewport()) {
        placeStageButtons();
        return false;
    }
    if (event->type() == QEvent::Resize &&
        (watched == m_stageTable || watched == m_airTable || watched == m_liftTable)) {
        auto* table = static_cast<QTableWidget*>(watched);
        // The new width is the table's already; its viewport follows when the table handles the event.
        fitColumns(table);
        return false;
    }
    if (event->type() == QEvent::FocusIn) {
        // The cell whose widget has the focus becomes current, and its row the selected stage.
        const QVariant row = watched->property(rowProperty);
        const QVariant column = watched->property(columnProperty);
        if (row.isValid() && column.isValid() && row.toInt() < m_stageTable->rowCount())
            m_stageTable->setCurrentCell(row.toInt(), column.toInt());
        const QVariant air = watched->property(airColumnProperty);
        if (row.isValid() && air.isValid() && row.toInt() < m_airTable->rowCount())
            m_airTable->setCurrentCell(row.toInt(), air.toInt());
        const QVariant lift = watched->property(liftColumnProperty);
        if (row.isValid() && lift.isValid() && row.toInt() < m_liftTable->rowCount())
            m_liftTable->setCurrentCell(row.toInt(), lift.toInt());
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace ascent::ui
