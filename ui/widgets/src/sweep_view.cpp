#include <ascent/widgets/sweep_view.hpp>

#include <ascent/charts/sweep_chart.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/scenario_document.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLinearGradient>
#include <QPainter>
#include <QPixmap>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>

namespace ascent::ui {

SweepView::SweepView(ScenarioDocument* document, QWidget* parent)
    : QWidget(parent)
    , m_document(document)
{
    setObjectName(QStringLiteral("sweep"));
    m_field = new QComboBox;
    m_field->setObjectName(QStringLiteral("sweepField"));
    m_field->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_field->setMinimumContentsLength(16);
    m_from = new QLineEdit;
    m_from->setObjectName(QStringLiteral("sweepFrom"));
    m_to = new QLineEdit;
    m_to->setObjectName(QStringLiteral("sweepTo"));
    for (QLineEdit* e : {m_from, m_to}) {
        e->setAlignment(Qt::AlignRight);
        e->setMaximumWidth(110);
    }
    m_count = new QSpinBox;
    m_count->setObjectName(QStringLiteral("sweepCount"));
    m_count->setRange(minSweepCount, maxSweepCount);
    m_count->setValue(11);
    m_onCharts = new QCheckBox;
    m_onCharts->setObjectName(QStringLiteral("sweepOnCharts"));
    m_fieldLabel = new QLabel;
    m_fieldLabel->setBuddy(m_field);
    m_fromLabel = new QLabel;
    m_fromLabel->setBuddy(m_from);
    m_toLabel = new QLabel;
    m_toLabel->setBuddy(m_to);
    m_countLabel = new QLabel;
    m_countLabel->setBuddy(m_count);
    m_scale = new QLabel;
    m_status = new QLabel;
    m_status->setWordWrap(true);
    m_chart = new SweepChart;
    m_chart->setObjectName(QStringLiteral("sweepChart"));

    auto* field = new QHBoxLayout;
    field->addWidget(m_fieldLabel);
    field->addWidget(m_field, 1);
    auto* range = new QHBoxLayout;
    for (QWidget* w :
         std::initializer_list<QWidget*>{m_fromLabel, m_from, m_toLabel, m_to, m_countLabel, m_count})
        range->addWidget(w);
    range->addStretch(1);
    auto* charts = new QHBoxLayout;
    m_scaleFrom = new QLabel;
    m_scaleTo = new QLabel;
    charts->addWidget(m_onCharts);
    charts->addStretch(1);
    auto* scale = new QHBoxLayout; // a row of its own: narrow enough beside the editor in either language
    scale->addWidget(m_scaleFrom);
    scale->addWidget(m_scale);
    scale->addWidget(m_scaleTo);
    scale->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    // In the Compare tab's page: no wider than a chart's tab beside the editor at 800 px.
    layout->setContentsMargins(2, 2, 2, 2);
    m_chart->setMinimumSize(280, 220);
    layout->addLayout(field);
    layout->addLayout(range);
    layout->addLayout(charts);
    layout->addLayout(scale);
    layout->addWidget(m_status);
    layout->addWidget(m_chart, 1);

    connect(m_field, &QComboBox::currentIndexChanged, this, [this] {
        if (m_filling)
            return;
        proposeRange();
        rerun();
    });
    for (QLineEdit* e : {m_from, m_to})
        connect(e, &QLineEdit::textEdited, this, &SweepView::rerun);
    connect(m_count, &QSpinBox::valueChanged, this, &SweepView::rerun);
    connect(m_onCharts, &QCheckBox::toggled, this, [this] {
        if (m_fieldsPending)
            refreshFields();
        rerun();
        Q_EMIT overlaysChanged();
    });
    connect(m_document, &ScenarioDocument::scenarioChanged, this, &SweepView::refreshFields);
    connect(m_document, &ScenarioDocument::solutionChanged, this, &SweepView::rerun);
    retranslate();
    refreshFields();
}

bool SweepView::wanted() const
{
    return isVisible() || m_onCharts->isChecked();
}

void SweepView::refreshFields()
{
    if (!wanted()) { // a live edit does not list the fields of a page nobody sees
        m_fieldsPending = true;
        return;
    }
    m_fieldsPending = false;
    const QStringList paths = Sweep::numberPaths(m_document->scenario());
    QStringList shown;
    for (int k = 0; k < m_field->count(); ++k)
        shown << m_field->itemData(k).toString();
    if (shown == paths)
        return;
    const QString chosen = m_field->currentData().toString();
    m_filling = true;
    m_field->clear();
    for (const QString& path : paths)
        m_field->addItem(Sweep::describePath(path), path);
    m_filling = false;
    // The one chosen before, else the payload: what a student asks about first ("how much can it carry?").
    const int again = m_field->findData(chosen);
    const int payload = m_field->findData(QStringLiteral("payload_mass"));
    m_field->setCurrentIndex(again >= 0 ? again : std::max(payload, 0));
    if (again < 0) // another field: a range of its own
        proposeRange();
}

void SweepView::proposeRange()
{
    const std::optional<double> v = Sweep::valueAt(m_document->scenario(), m_field->currentData().toString());
    const double value = v.value_or(0.0);
    const double from = value == 0.0 ? 0.0 : value * 0.5, to = value == 0.0 ? 1.0 : value * 1.5;
    m_from->setText(compactNumber(std::min(from, to)));
    m_to->setText(compactNumber(std::max(from, to)));
}

void SweepView::rerun()
{
    if (!wanted()) {
        m_pending = true;
        return;
    }
    m_pending = false;
    const QString path = m_field->currentData().toString();
    double from = 0.0, to = 0.0;
    const bool fromOk = parseNumber(m_from->text(), from), toOk = parseNumber(m_to->text(), to);
    QString problem;
    if (path.isEmpty())
        problem = tr("The scenario has no number to sweep.");
    else if (!fromOk || !std::isfinite(from))
        problem = tr("“From” must be a number.");
    else if (!toOk || !std::isfinite(to))
        problem = tr("“To” must be a number.");
    else if (from == to)
        problem = tr("“From” and “To” must differ.");
    if (!problem.isEmpty()) {
        m_status->setText(problem);
        m_result = {};
        m_variants.clear();
        m_chart->setSweep({}, std::nullopt);
        Q_EMIT overlaysChanged();
        return;
    }
    SweepRange range{path, from, to, m_count->value()};
    // The variants' curves with a fifth of the scenario's samples at most: a family of thin lines reads the
    // same, and a live edit solves and draws each of them with every frame. Their numbers (burnout,
    // apogee, losses) do not depend on the samples.
    model::Scenario scenario = m_document->scenario();
    scenario.samples = std::clamp(scenario.samples / 5, 2, 200);
    m_result = Sweep::run(scenario, path, range.values());
    const auto invalid = std::count_if(m_result.variants.begin(), m_result.variants.end(),
                                       [](const SweepVariant& v) { return !v.solution; });
    const auto first = std::find_if(m_result.variants.begin(), m_result.variants.end(),
                                    [](const SweepVariant& v) { return !v.solution; });
    m_status->setText(invalid == 0 ? tr("Every variant has a solution.")
                                   : tr("%1 of %2 variants have no solution, the first at %3: %4")
                                         .arg(invalid)
                                         .arg(m_result.variants.size())
                                         .arg(compactNumber(first->value), first->error));
    // The results chart only where it is seen: the variants on the charts need no picture of it.
    if (isVisible())
        m_chart->setSweep(m_result, Sweep::valueAt(m_document->scenario(), path));
    else
        m_chartPending = true;
    makeVariants();
    // The scale's two ends: the first value's colour at the left, the last's at the right.
    m_scaleFrom->setText(compactNumber(from));
    m_scaleTo->setText(compactNumber(to));
    if (m_onCharts->isChecked())
        Q_EMIT overlaysChanged();
}

std::vector<OverlayRun> SweepView::overlays() const
{
    return m_onCharts->isChecked() ? m_variants : std::vector<OverlayRun>{};
}

void SweepView::makeVariants()
{
    m_variants = sweepOverlays(m_result, Sweep::valueAt(m_document->scenario(), m_result.path));
}

void SweepView::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (m_fieldsPending)
        refreshFields();
    if (m_pending)
        rerun();
    else if (m_chartPending)
        m_chart->setSweep(m_result, Sweep::valueAt(m_document->scenario(), m_result.path));
    m_chartPending = false;
}

void SweepView::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        m_filling = true;
        for (int k = 0; k < m_field->count(); ++k)
            m_field->setItemText(k, Sweep::describePath(m_field->itemData(k).toString()));
        m_filling = false;
        rerun();
    }
    QWidget::changeEvent(event);
}

void SweepView::retranslate()
{
    m_fieldLabel->setText(tr("&Field:"));
    m_fromLabel->setText(tr("F&rom:"));
    m_toLabel->setText(tr("&To:"));
    m_countLabel->setText(tr("&Variants:"));
    m_onCharts->setText(tr("&Draw the variants on the charts"));
    m_onCharts->setToolTip(tr("Every variant with a solution on V(t), the trajectory and the other charts, "
                              "coloured from the first value (dark) to the last (light)"));
    m_field->setToolTip(tr("The number of the scenario to vary; each edit of the scenario solves every "
                           "variant again"));
    QPixmap bar(120, 12);
    QPainter painter(&bar);
    for (int x = 0; x < bar.width(); ++x) {
        painter.setPen(sweepColour(double(x) / (bar.width() - 1)));
        painter.drawLine(x, 0, x, bar.height());
    }
    painter.end();
    m_scale->setPixmap(bar);
    m_scale->setToolTip(tr("The colour of each variant on the charts: from the first value to the last"));
}

} // namespace ascent::ui
