// ascent-bench: measures what the user feels. Prints one line per figure:
//   live_edit median_ms=… p99_ms=… rendered_ms=…
//                                     value change → solve → every chart in view updated → the window
//                                     repainted by the event loop, for Example 4.2 (see liveEdit);
//                                     live_edit_<example> likewise for the shipped numerical-flight examples
//                                     (drag, gravity turn, lifting ascent)
//   startup_ms=…                      `ascent --screenshot x.bmp`, exec to exit: an upper bound of the time
//                                     to the first painted window (it also writes the image and exits)
//   peak_rss_mb=…                     peak resident memory of that window with Example 4.2
//   closed_form_us=…                  solve() of a three-stage scenario with 1000-point curves, closed
//                                     form only
//   trajectory_ms=…                   the numerical trajectory of Example 4.2 with drag at 1e-10 relative
//                                     tolerance
//   compare_ms median_ms=… p99_ms=…   live_edit of Example 4.2 with four pinned runs overlaid
//   sweep_ms median_ms=… p99_ms=…     live_edit of Example 4.2 with a 25-value sweep of
//                                     stages[0].propellant_mass drawn on the charts: every variant solved
//                                     with its numerical flight, the visible chart and the window painted
//   sweep_solve_ms median_ms=…        that sweep's solves alone (ui::Sweep, as --sweep runs it)
// Medians of repeated runs; the machine is shared and noisy, so compare figures measured side by side.
#include <ascent/document/language.hpp>
#include <ascent/document/scenario_document.hpp>
#include <ascent/document/sweep.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>
#include <ascent/model/trajectory.hpp>
#include <ascent/widgets/app_style.hpp>
#include <ascent/widgets/main_window.hpp>
#include <ascent/widgets/sweep_view.hpp>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QImage>
#include <QLineEdit>
#include <QPainter>
#include <QProcess>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTextStream>
#include <QUndoStack>

#if defined(Q_OS_UNIX)
#include <sys/resource.h>
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

using namespace ascent;

namespace {

double percentile(std::vector<double> v, double p)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const double index = p * double(v.size() - 1);
    const auto lo = std::size_t(index);
    const auto hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (index - double(lo));
}

model::Scenario threeStages()
{
    model::Scenario s;
    s.title = "three stages";
    s.payloadMass = 500;
    auto stage = [](double empty, double propellant, double isp, double flow) {
        model::StageInput st;
        st.emptyMass = empty;
        st.propellantMass = propellant;
        st.isp = isp;
        st.massFlow = flow;
        return st;
    };
    s.stages = {stage(4000, 36000, 2700, 300), stage(1200, 9800, 3000, 80), stage(400, 2600, 3300, 20)};
    return s;
}

/// ASCENT_BENCH_WIDGETS: which widgets the frame's paint goes to. Each visible widget is painted alone
/// (without its children) many times into the frame; the most expensive are printed as comments.
void paintCostByWidget(QWidget& window, QImage& frame)
{
    struct Cost {
        double ms;
        QString name;
    };
    std::vector<Cost> costs;
    const QList<QWidget*> widgets = window.findChildren<QWidget*>();
    for (QWidget* w : widgets) {
        if (!w->isVisible() || w->size().isEmpty())
            continue;
        QElapsedTimer t;
        t.start();
        constexpr int repeats = 20;
        for (int k = 0; k < repeats; ++k) {
            QPainter painter(&frame);
            w->render(&painter, QPoint(), QRegion(), QWidget::DrawWindowBackground);
        }
        costs.push_back(
            {double(t.nsecsElapsed()) / 1e6 / repeats,
             QString::fromLatin1(w->metaObject()->className()) + u' ' + w->objectName() +
                 QStringLiteral(" in ") +
                 QString::fromLatin1(w->parentWidget() ? w->parentWidget()->metaObject()->className() : "") +
                 u' ' + QString::number(w->width()) + u'x' + QString::number(w->height())});
    }
    std::sort(costs.begin(), costs.end(), [](const Cost& a, const Cost& b) { return a.ms > b.ms; });
    double total = 0.0;
    for (const Cost& c : costs)
        total += c.ms;
    std::printf("# widgets painted alone: %zu, sum %.2f ms\n", costs.size(), total);
    for (std::size_t k = 0; k < std::min<std::size_t>(25, costs.size()); ++k)
        std::printf("#   %.3f ms  %s\n", costs[k].ms, qPrintable(costs[k].name));
    // Overdraw: each widget that fills its own background writes its visible area once more (a memory
    // fill, bound by the memory's bandwidth at this size).
    long long filled = 0;
    for (QWidget* w : widgets) {
        const bool fills = w->autoFillBackground() || w->testAttribute(Qt::WA_StyledBackground);
        if (!w->isVisible() || !fills || w->testAttribute(Qt::WA_OpaquePaintEvent) ||
            w->testAttribute(Qt::WA_NoSystemBackground))
            continue;
        const QRect visible = w->visibleRegion().boundingRect();
        filled += qint64(visible.width()) * visible.height();
        std::printf("# fills its background: %s %s in %s, visible %dx%d\n", w->metaObject()->className(),
                    qPrintable(w->objectName()),
                    w->parentWidget() ? w->parentWidget()->metaObject()->className() : "", visible.width(),
                    visible.height());
    }
    std::printf("# background fills: %.2f windows' area beside the window's own\n",
                double(filled) / (double(window.width()) * window.height()));
}

/// Counts the paint events the widgets get: whether the event loop's turn after an edit painted the window.
class PaintCounter : public QObject {
public:
    int paints = 0;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (event->type() == QEvent::Paint && watched->isWidgetType())
            ++paints;
        return QObject::eventFilter(watched, event);
    }
};

/// One figure of the live edit: `name` for the example `id` or the scenario file `path`, the window set up
/// by `setUp` once the scenario is open (runs pinned, a sweep drawn).
///
/// A frame is what the running application does for one edit: the edit (solve, every chart in view updated,
/// the editor's fields), then one turn of the event loop, which lays out what changed and repaints it (the
/// UpdateRequest the widgets posted). Where a platform left the window unpainted in that turn, the frame
/// paints it at once (`repaint`), so that no frame is counted without its paint. `rendered_ms` adds a
/// render of the whole window on top of each frame: the figure this bench printed before it counted the
/// paint the event loop does, kept for comparisons with older builds.
void liveEdit(int iterations, const char* name, const QString& id, const QString& path = {},
              const std::function<void(ui::MainWindow&)>& setUp = {})
{
    if (!path.isEmpty() && !QFileInfo::exists(path)) {
        // openFile would ask in a message box, which nobody closes here.
        std::fprintf(stderr, "ascent-bench: %s: no such file\n", qPrintable(path));
        std::exit(2);
    }
    ui::MainWindow window;
    window.setAttribute(Qt::WA_DontShowOnScreen);
    window.resize(1400, 900);
    window.show();
    if (!path.isEmpty() ? !window.openFile(path) : !window.openExample(id)) {
        std::printf("# cannot open %s\n", qPrintable(path.isEmpty() ? id : path));
        return;
    }
    if (setUp)
        setUp(window);
    QCoreApplication::processEvents();
    PaintCounter counter;
    qApp->installEventFilter(&counter);
    QImage frame(window.size(), QImage::Format_ARGB32_Premultiplied);
    ui::ScenarioDocument* doc = window.document();
    std::vector<double> ms, rendered;
    ms.reserve(std::size_t(iterations));
    rendered.reserve(std::size_t(iterations));
    int unpainted = 0;
    const double loaded = doc->scenario().payloadMass;
    for (int k = 0; k < iterations; ++k) {
        const double payload = loaded * (1.0 + 0.002 * (k % 50)); // a student dragging a spin box
        const int paintsBefore = counter.paints;
        QElapsedTimer t;
        t.start();
        doc->editField(
            QStringLiteral("payload_mass"), [payload](model::Scenario& s) { s.payloadMass = payload; },
            QStringLiteral("bench"));
        const double edited = double(t.nsecsElapsed()) / 1e6;
        QCoreApplication::processEvents();
        if (counter.paints == paintsBefore) {
            ++unpainted;
            window.repaint();
        }
        ms.push_back(double(t.nsecsElapsed()) / 1e6);
        QPainter painter(&frame);
        window.render(&painter);
        painter.end();
        rendered.push_back(double(t.nsecsElapsed()) / 1e6);
        if (qEnvironmentVariableIsSet("ASCENT_BENCH_DETAIL"))
            std::printf("# edit %.2f ms, event loop and its paint %.2f ms, whole-window render %.2f ms\n",
                        edited, ms.back() - edited, rendered.back() - ms.back());
    }
    qApp->removeEventFilter(&counter);
    std::printf("%s median_ms=%.3f p99_ms=%.3f rendered_ms=%.3f\n", name, percentile(ms, 0.5),
                percentile(ms, 0.99), percentile(rendered, 0.5));
    if (unpainted > 0)
        std::printf("# %s: %d of %d frames were not painted by the event loop; painted with repaint()\n",
                    name, unpainted, iterations);
    if (qEnvironmentVariableIsSet("ASCENT_BENCH_WIDGETS"))
        paintCostByWidget(window, frame);
}

/// Runs `ascent` with arguments; returns wall milliseconds and the largest peak RSS of the children so far
/// in MiB (0 where the platform does not say).
std::pair<double, double> runChild(const QStringList& arguments)
{
    QElapsedTimer t;
    t.start();
    QProcess child;
    child.start(QStringLiteral(ASCENT_EXECUTABLE), arguments);
    child.waitForFinished(60000);
    const double ms = double(t.nsecsElapsed()) / 1e6;
    double peak = 0.0;
#if defined(Q_OS_UNIX)
    struct rusage usage {};
    if (getrusage(RUSAGE_CHILDREN, &usage) == 0)
        peak = double(usage.ru_maxrss) / 1024.0; // kilobytes on Linux
#endif
    return {ms, peak};
}

void startupAndMemory(int iterations)
{
    QTemporaryDir dir;
    // BMP: the figure is the start-up, not the PNG encoder (about 70 ms for 1400×900 here).
    const QString png = dir.filePath(QStringLiteral("window.bmp"));
    qputenv("QT_QPA_PLATFORM", "offscreen");
    std::vector<double> ms, rss;
    for (int k = 0; k < std::max(3, iterations / 10); ++k) {
        const auto [wall, peak] = runChild({"--example", "4.2", "--screenshot", png});
        ms.push_back(wall);
        rss.push_back(peak);
    }
    std::printf("startup_ms=%.1f\n", percentile(ms, 0.5));
    std::printf("peak_rss_mb=%.1f\n", percentile(rss, 0.5));
}

void closedForm(int iterations)
{
    const model::Scenario s = threeStages();
    std::vector<double> us;
    double sink = 0;
    for (int k = 0; k < iterations * 5; ++k) {
        QElapsedTimer t;
        t.start();
        const model::Solution solution = model::solve(s, {.numerical = false});
        us.push_back(double(t.nsecsElapsed()) / 1e3);
        sink += solution.curves.altitude.back();
    }
    std::printf("closed_form_us=%.1f\n", percentile(us, 0.5));
    if (sink == 0)
        std::printf("# (unexpected zero)\n");
}

/// Four runs pinned, each with another payload, before the live edit of compare_ms.
void pinFourRuns(ui::MainWindow& window)
{
    ui::ScenarioDocument* doc = window.document();
    for (int k = 0; k < 4; ++k) {
        const double payload = 150.0 + 50.0 * k;
        doc->editField(
            QStringLiteral("payload_mass"), [payload](model::Scenario& s) { s.payloadMass = payload; },
            QStringLiteral("bench"));
        window.pinRun();
    }
    doc->undoStack()->setIndex(0);
}

/// The Sweep page of sweep_ms: 25 values of the first stage's propellant, drawn on the charts.
void sweepOnTheCharts(ui::MainWindow& window)
{
    // As a person sets it up: on the Sweep page, then back to V(t) to edit and watch.
    window.tabs()->setCurrentWidget(window.compareTabs());
    window.compareTabs()->setCurrentWidget(window.sweepView());
    ui::SweepView* sweep = window.sweepView();
    sweep->fieldBox()->setCurrentIndex(
        sweep->fieldBox()->findData(QStringLiteral("stages[0].propellant_mass")));
    sweep->fromEdit()->setText(QStringLiteral("4000"));
    sweep->toEdit()->setText(QStringLiteral("9000"));
    sweep->countBox()->setValue(25);
    sweep->onChartsBox()->setChecked(true);
    window.tabs()->setCurrentIndex(0);
}

/// A 25-value sweep of Example 4.2's first-stage propellant, each variant read back through the file's
/// rules and solved with its numerical flight on the thread pool (ui::Sweep, as --sweep and the Python
/// module run it); the window's drawing of the family of curves is not part of it (sweep_ms has it).
void sweepSolve(int iterations)
{
    const model::Scenario s = model::textbookExample("4.2")->scenario;
    std::vector<double> values;
    for (int k = 0; k < 25; ++k)
        values.push_back(4000.0 + 5000.0 * k / 24);
    std::vector<double> ms;
    std::size_t solved = 0;
    for (int k = 0; k < std::max(3, iterations / 4); ++k) {
        QElapsedTimer t;
        t.start();
        const ui::SweepResult r = ui::Sweep::run(s, QStringLiteral("stages[0].propellant_mass"), values);
        ms.push_back(double(t.nsecsElapsed()) / 1e6);
        solved += r.variants.size();
    }
    std::printf("sweep_solve_ms median_ms=%.3f p99_ms=%.3f (%zu variants)\n", percentile(ms, 0.5),
                percentile(ms, 0.99), solved / ms.size());
}

void trajectory(int iterations)
{
    // Example 4.2 in the US 1976 atmosphere with drag on both stages.
    model::Scenario s = model::textbookExample("4.2")->scenario;
    s.atmosphere = model::AtmosphereModel::Us1976;
    s.stages[0].dragCoefficient = 0.3;
    s.stages[0].referenceArea = 0.8;
    s.stages[1].dragCoefficient = 0.25;
    s.stages[1].referenceArea = 0.3;
    model::Issues issues;
    const model::Vehicle vehicle = model::resolve(s, issues);
    model::TrajectoryOptions options;
    options.relativeTolerance = 1e-10;
    options.absoluteTolerance = 1e-10;
    std::vector<double> ms;
    double sink = 0;
    for (int k = 0; k < iterations * 2; ++k) {
        QElapsedTimer t;
        t.start();
        const auto flight = model::flyNumerically(s, vehicle, options);
        ms.push_back(double(t.nsecsElapsed()) / 1e6);
        sink += flight ? flight->apogee.value_or(model::FlightPoint{}).altitude : 0.0;
    }
    std::printf("trajectory_ms=%.3f\n", percentile(ms, 0.5));
    if (sink == 0)
        std::printf("# (unexpected zero)\n");
}

} // namespace

int main(int argc, char** argv)
{
    QStandardPaths::setTestModeEnabled(true); // leave the user's settings alone
    QApplication app(argc, argv);
    if (!qEnvironmentVariableIsSet("ASCENT_BENCH_PLAIN_STYLE"))
        ui::AppStyle::install(); // as the application runs
    ui::Language::apply(QStringLiteral("en"));
    int iterations = 200;
    const QStringList args = QCoreApplication::arguments();
    const auto at = args.indexOf(QStringLiteral("--iterations"));
    if (at > 0 && at + 1 < args.size())
        iterations = std::max(1, args[at + 1].toInt());
    // --only live_edit,closed_form,…: just these figures (for profiling one of them).
    const auto only = args.indexOf(QStringLiteral("--only"));
    const QStringList chosen =
        only > 0 && only + 1 < args.size() ? args[only + 1].split(u',') : QStringList{};
    const auto wanted = [&chosen](const char* name) {
        return chosen.isEmpty() || chosen.contains(QLatin1String(name));
    };
    if (wanted("live_edit"))
        liveEdit(iterations, "live_edit", QStringLiteral("4.2"));
    for (const char* example : {"sounding-rocket-drag", "gravity-turn", "lifting-ascent"}) {
        const QByteArray name = QByteArray("live_edit_") + QByteArray(example).replace('-', '_');
        if (wanted(name.constData()))
            liveEdit(iterations / 2, name.constData(), {},
                     QStringLiteral(ASCENT_EXAMPLES_DIR "/") + QLatin1String(example) +
                         QStringLiteral(".ascent.json"));
    }
    if (wanted("startup") || wanted("peak_rss"))
        startupAndMemory(iterations);
    if (wanted("closed_form"))
        closedForm(iterations);
    if (wanted("trajectory"))
        trajectory(iterations);
    if (wanted("compare"))
        liveEdit(iterations, "compare_ms", QStringLiteral("4.2"), {}, pinFourRuns);
    if (wanted("sweep"))
        liveEdit(std::max(10, iterations / 4), "sweep_ms", QStringLiteral("4.2"), {}, sweepOnTheCharts);
    if (wanted("sweep_solve"))
        sweepSolve(iterations);
    return 0;
}
