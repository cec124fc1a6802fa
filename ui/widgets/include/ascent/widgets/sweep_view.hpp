#pragma once
// The Sweep page of the Compare tab: one number of the scenario varied over a range, every variant solved
// again with each edit; the results against the value (SweepChart), and, where asked, every variant drawn
// on the charts in a colour along the range.
#include <ascent/charts/solution_chart.hpp>
#include <ascent/document/sweep.hpp>

#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace ascent::ui {

class ScenarioDocument;
class SweepChart;

class SweepView : public QWidget {
    Q_OBJECT
public:
    explicit SweepView(ScenarioDocument* document, QWidget* parent = nullptr);

    QComboBox* fieldBox() const { return m_field; }
    QLineEdit* fromEdit() const { return m_from; }
    QLineEdit* toEdit() const { return m_to; }
    QSpinBox* countBox() const { return m_count; }
    QCheckBox* onChartsBox() const { return m_onCharts; }
    SweepChart* chart() const { return m_chart; }
    const SweepResult& result() const { return m_result; }
    /// The variants the charts draw beside the scenario: every one with a solution, coloured along the
    /// range (colourAt), while "Draw on the charts" is ticked; none otherwise.
    std::vector<OverlayRun> overlays() const;
    /// The colour of the sweep's scale at `f` from 0 (its first value) to 1 (its last): a perceptually even
    /// scale from dark blue-violet through green to olive, dark enough on white at every point.
    static QColor colourAt(double f);

Q_SIGNALS:
    /// The variants drawn on the charts changed (a new sweep, the box ticked or unticked).
    void overlaysChanged();

protected:
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void retranslate();
    /// The fields of the scenario now, the chosen one kept where it still exists.
    void refreshFields();
    /// The range of a newly chosen field: half to one and a half times its value.
    void proposeRange();
    /// Solves the variants again (where the page is shown or the charts draw them) and draws them.
    void rerun();
    bool wanted() const;
    /// The variants with a solution as the charts draw them, from m_result.
    void makeVariants();

    ScenarioDocument* m_document;
    QLabel* m_fieldLabel;
    QComboBox* m_field;
    QLabel* m_fromLabel;
    QLineEdit* m_from;
    QLabel* m_toLabel;
    QLineEdit* m_to;
    QLabel* m_countLabel;
    QSpinBox* m_count;
    QCheckBox* m_onCharts;
    QLabel* m_scale;     ///< the colour scale
    QLabel* m_scaleFrom; ///< its two ends' values
    QLabel* m_scaleTo;
    QLabel* m_status;
    SweepChart* m_chart;
    SweepResult m_result;
    std::vector<OverlayRun> m_variants;
    bool m_pending = false; ///< the variants are out of date while nothing shows them
    bool m_filling = false;
    bool m_fieldsPending = false; ///< the list of fields is out of date while nothing uses it
    bool m_chartPending = false;  ///< the results chart is out of date while the page is hidden
};

} // namespace ascent::ui
