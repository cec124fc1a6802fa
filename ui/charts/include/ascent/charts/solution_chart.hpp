#pragma once
// A chart that shows one aspect of a Solution. Every chart of the window and of the headless export is one
// of these, so both draw with the same code.
#include <ascent/document/data_table.hpp>
#include <ascent/model/solution.hpp>

#include <QAbstractAxis>
#include <QChartView>
#include <QColor>
#include <QPen>
#include <QPointer>
#include <QSet>
#include <QString>
#include <QStringList>
#include <QValueAxis>
#include <QVector>
#include <QXYSeries>

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace ascent::ui {

class ColourBar;
class CursorReadout;

enum class ChartKind {
    VelocityAltitude,
    PayloadRatioMap,
    Staging,
    MassBudget,
    Trajectory,
    Orbit,
    FlightHistory,
    FlightConditions,
    Losses,
    FlowRegime,
    Aerodynamics,
    Sweep, ///< results against a swept value: not a tab of its own, not among allChartKinds()
};

/// All kinds, in the order of the window's tabs.
const std::vector<ChartKind>& allChartKinds();
/// File name without extension, e.g. "velocity-altitude".
QString chartFileName(ChartKind kind);
/// Translated title, e.g. "Velocity and altitude".
QString chartTitle(ChartKind kind);
/// Translated short title for the window's tab, e.g. "V(t), h(t)"; the tab's tooltip has chartTitle().
QString chartTabTitle(ChartKind kind);

/// Every point given to a series of a chart, before a line is simplified for drawing (the series holds
/// only the points that show at its axes' scale; see setPoints in chart_support.hpp).
QList<QPointF> sampledPoints(const QXYSeries* series);

/// The chart's data for CSV and the clipboard: one column per curve's quantity, every sample (not only the
/// points drawn), NaN where a value does not exist.
using ChartTable = DataTable;

/// The colour bar of a sweep's variants on the charts: the quantity swept (its symbol, translated) and the
/// values at the two ends of sweepColour's range.
struct ColourScale {
    QString quantity;
    double from = 0.0;
    double to = 0.0;
    bool operator==(const ColourScale&) const = default;
};

/// A run drawn beside the chart's own solution (a pinned run, or a scenario of --compare): its curves in a
/// colour and dash of their own, named in the legend.
struct OverlayRun {
    QString name;
    std::shared_ptr<const model::Solution> solution;
    int style = 0; ///< overlayPen(style): the same run looks the same on every chart
    /// A variant of a sweep: a thin solid line of this colour (along the sweep's colour scale) in place of
    /// the style's pen; invalid for a pinned run.
    QColor colour = {};
    bool inLegend = true; ///< a sweep's variants are named by the colour bar instead
    /// A variant of a sweep: the sweep's colour bar, which a chart shows below its legend.
    std::optional<ColourScale> scale = {};
    bool operator==(const OverlayRun&) const = default;
};

/// The pen of an overlaid run: a colour of a palette safe for colour-blind readers (Okabe and Ito) with a
/// dash of its own, so that runs differ in more than colour; `style` wraps around.
QPen overlayPen(int style);
/// The marker shape of an overlaid run's points (design points, burnouts).
int overlayMarkerShape(int style);
/// The colour of a sweep's variant at `f` from 0 (its first value) to 1 (its last): viridis, a perceptually
/// even scale from dark blue-violet through green to olive, short of its yellow end, which is too pale on
/// white.
QColor sweepColour(double f);

class SolutionChart : public QChartView {
    Q_OBJECT
public:
    explicit SolutionChart(QWidget* parent = nullptr);
    ~SolutionChart() override;
    /// Shows the solution, which the chart keeps (shown()) while it is drawn. An invalid one keeps the last
    /// valid picture, marked as stale.
    void setSolution(std::shared_ptr<const model::Solution> solution);
    /// The same with a copy of `solution`.
    void setSolution(const model::Solution& solution);
    virtual ChartKind kind() const = 0;
    /// The data drawn, for CSV export.
    virtual ChartTable table() const = 0;
    /// Re-translates titles, axes and legends (after a language change).
    virtual void retranslate() = 0;
    bool isStale() const { return m_stale; }
    /// Draws these runs over the solution, where the chart can (overlaysRuns()); an invalid run is left out.
    void setOverlays(std::vector<OverlayRun> runs);
    const std::vector<OverlayRun>& overlays() const { return m_overlays; }
    /// Whether the chart draws overlaid runs at all (the bars and the orbit do not).
    virtual bool overlaysRuns() const { return false; }
    /// The lines and markers drawn for the overlaid runs, for tests: each run's in order.
    const std::vector<QXYSeries*>& overlaySeries() const { return m_overlaySeries; }
    /// The colour bar of the sweep's variants drawn on the chart (null while there is none), for tests.
    const ColourBar* colourBar() const;
    /// The read-out that follows the cursor over the plot (null before the cursor first came), for tests.
    const CursorReadout* readout() const { return m_readout.get(); }
    /// The chart's title as the chart gives it, on one line (the one shown may be on several: fitChartTitle).
    QString wholeTitle() const;
    /// Resets zoom and pan to show all data.
    virtual void resetZoom();
    /// Colours the background, titles, axes and legend from the widget's palette, so that the chart follows
    /// the system's light or dark theme. The series keep their own colours. The legend shows names it elides
    /// as tooltips.
    void applyPalette();
    /// Takes over what a person set in another chart of the same kind beyond the solution (the polar
    /// parameters of the aerodynamics chart), so that an exported copy shows what the window shows.
    virtual void copyViewSettings(const SolutionChart& other) { Q_UNUSED(other); }
    /// Whether the chart has such settings: what it draws then depends on more than the solution shown.
    virtual bool hasViewSettings() const { return false; }
    /// Lays the chart out for its size now, with its ticks spaced and its legend placed (which the window
    /// leaves to its event loop), until nothing moves: before it is drawn into an image.
    void settleLayout();

protected:
    /// One curve of an overlaid run, on the chart's axes; `markers` for points (a design point) rather than
    /// a line.
    struct OverlayCurve {
        QList<QPointF> points;
        QAbstractAxis* x = nullptr; ///< a value axis, or a bar chart's categories (x = the category's index)
        QAbstractAxis* y = nullptr;
        bool markers = false;
        QString quantity; ///< what the curve is ("V", "h"), in its tooltip
    };
    /// The curves of one run that the chart overlays, as it draws its own (none by default).
    virtual std::vector<OverlayCurve> overlayCurves(const model::Solution& run) const
    {
        Q_UNUSED(run);
        return {};
    }
    /// Draws a valid solution: the one shown() has from now on.
    virtual void showSolution(const model::Solution& solution) = 0;
    /// The last valid solution given, which the chart draws (an empty one before the first).
    const model::Solution& shown() const;
    /// Sets the chart's title when it is another: Qt Charts lays the whole chart out again (the legend and
    /// the axes, each text measured by laying it out) for every title set, the same one too; each chart set
    /// its title with every solution, and so every frame of a live edit was laid out again.
    void setChartTitle(const QString& title);
    /// The same for the chart's locale (the application's, for the axes' numbers): Qt Charts lays the chart
    /// out again for every locale set.
    void setChartLocale();
    /// Puts the titles and names in the current language for the solution drawn, and draws nothing: what a
    /// chart whose retranslate() also draws its solution again overrides (its showSolution draws once and
    /// then sets the texts; the second drawing placed every label and set every line again). By default
    /// retranslate().
    virtual void setTexts() { retranslate(); }
    /// Called in a settled layout of a shown chart, after its axis titles are fitted: a chart whose own texts
    /// Qt Charts shortens to fit (the names of bar categories) puts shorter ones there.
    virtual bool fitLabels() { return false; } ///< whether it put any anew
    /// The texts the chart shows outside its legend (axis titles and numbers, category names, its title), as
    /// Qt Charts shows them: a text it shortened to fit ends in "...".
    QSet<QString> shownTexts() const;
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    /// The read-out follows the cursor over the plot (not while a button is held: a zoom's rubber band).
    void mouseMoveEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    /// Draws the overlays' curves for the solution shown, each series kept while its run's curves keep
    /// their axes, and widens an axis that does not reach them.
    void drawOverlays();
    /// Tells the axes what the overlays reach (setAxisReach), before the chart fits them for its solution.
    void setOverlayReach();
    /// The lowest and highest value of the curves' points on each value axis (categories reach themselves).
    static std::map<QValueAxis*, QPointF> reachOf(const std::vector<OverlayCurve>& curves);
    /// Widens the tick step of an axis whose labels would run into each other (a narrow chart): see
    /// spaceTicks in chart_support.hpp. Again when the plot area, an axis's range or its step changes.
    void spaceTicks();
    /// A legend whose names Qt Charts shortens moves: from beside the plot to a row below it (long names in a
    /// narrow chart) if they fit there without shortening an axis's numbers, else, and from below, to rows
    /// below the plot, as many as the names need. Back to the chart's own place once the chart is wider than
    /// where they were shortened, or when the names change.
    void placeLegend();
    /// The legend, detached from the chart's layout, in as many rows as its names need below the plot, in a
    /// band of the chart's bottom margin.
    void layOutLegendRows();
    /// Widens the chart's bottom margin by `band` pixels for the legend's rows (none: 0).
    void setLegendBand(double band);
    /// The colour bar of the overlays' sweep, in a band of the bottom margin below the legend; none without
    /// a sweep among the overlays, or where the chart draws no overlays.
    void showColourBar();
    /// Puts the colour bar in its band, centred below the plot: again when the plot area moves.
    void placeColourBar();
    /// An axis title Qt Charts shortens to fit ("dopravní číslo λ = m_PL / (m_...", or "..." for a vertical
    /// one squeezed between four axes) gives way to its short one (setAxisTitle: "λ [1]"), and one shortened
    /// even so to none; whole again once the chart is larger than where it was shortened.
    bool fitAxisTitles(); ///< whether it put any title anew
    /// A chart title Qt Charts would shorten goes on two lines or more (broken between its parts, see wrapped
    /// in chart_support.hpp); on one again once the chart is wider than where it was broken.
    bool fitChartTitle(); ///< whether it put the title anew
    /// The whole axis titles and chart title again, as the chart set them (before a new solution).
    void unfitTexts();
    /// Whether the chart and its legend are laid out, with no new layout asked for since.
    bool layoutSettled() const;
    /// After a layout of the chart or its legend, the legend and the axis titles are placed again: Qt Charts
    /// lays a detached legend out its own way (one row past the edge) when its markers change.
    bool eventFilter(QObject* watched, QEvent* event) override;
    void placeLegendLater();

    std::shared_ptr<const model::Solution> m_shown; ///< shared with the document, never changed
    std::vector<OverlayRun> m_overlays;
    std::vector<QXYSeries*> m_overlaySeries;
    std::vector<int> m_overlayStyles;                    ///< the style each of m_overlaySeries is drawn in
    std::vector<std::pair<QColor, bool>> m_overlayLooks; ///< and its run's colour and legend entry
    std::vector<QPointer<QValueAxis>> m_reachedAxes;     ///< the axes setOverlayReach gave a reach
    bool m_stale = false;
    bool m_spacing = false;      ///< spaceTicks waits (within an update) or is at work
    bool m_layoutWaits = false;  ///< a layout request of the chart held back while the view is hidden
    bool m_legendQueued = false; ///< placeLegend will run from the event loop
    Qt::Alignment m_legendHome = Qt::AlignBottom; ///< where the chart itself puts its legend: below or right
    enum class LegendPlace { Home, Other, Rows };
    LegendPlace m_legendPlace = LegendPlace::Home; ///< where placeLegend put the legend
    double m_legendBand = 0.0;                     ///< the bottom margin's pixels for the legend's rows
    std::unique_ptr<CursorReadout> m_readout;      ///< its items owned by the chart
    ColourBar* m_colourBar = nullptr;              ///< owned by the chart
    double m_colourBarBand = 0.0;       ///< the bottom margin's pixels for the colour bar, below the legend's
    double m_legendShortenedHome = 0.0; ///< the chart width at which the names there were shortened
    double m_legendMoveFailed = 0.0;    ///< the chart width at which a row below was no better
    int m_shortenedElsewhere = 0;       ///< texts outside the legend shortened before it moved
    QString m_legendNames;              ///< the names placeLegend last saw
    struct FullTitle {
        QPointer<QAbstractAxis> axis;
        QString title;
    };
    std::vector<FullTitle> m_fullTitles; ///< axes showing their short titles or none, and their whole ones
    QString m_wholeChartTitle;   ///< the chart's title as it set it, while fitChartTitle shows it on lines
    QString m_wrappedChartTitle; ///< what fitChartTitle shows
    QSizeF m_chartTitleWrappedAt;
    QSizeF m_shortTitlesAt; ///< the chart's size when they were shortened
};

/// A new chart of the given kind.
std::unique_ptr<SolutionChart> makeChart(ChartKind kind, QWidget* parent = nullptr);

} // namespace ascent::ui
