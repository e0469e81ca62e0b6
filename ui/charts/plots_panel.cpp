#include "ui/charts/plots_panel.h"

#include "ui/charts/decimate.h"
#include "ui/charts/overview_strip.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <QMouseEvent>
#include <QWheelEvent>
#include <QtCharts/QChart>
#include <QtCharts/QLegendMarker>

#include <algorithm>
#include <cmath>

using namespace QtCharts;

namespace sp::ui {

void ClickableChartView::mousePressEvent(QMouseEvent* e)
{
    m_press = e->pos();
    QChartView::mousePressEvent(e);
}

void ClickableChartView::mouseReleaseEvent(QMouseEvent* e)
{
    if (e->button() == Qt::LeftButton && (e->pos() - m_press).manhattanLength() < 4) {
        emit clickedAt(chart()->mapToValue(chart()->mapFromScene(mapToScene(e->pos()))));
        // A click is not a zoom: let the rubber band see a release without a drag.
    }
    QChartView::mouseReleaseEvent(e);
}

void ClickableChartView::wheelEvent(QWheelEvent* e)
{
    // Wheel pans along x by a tenth of the plot width per step.
    const qreal steps = e->angleDelta().y() / 120.0;
    chart()->scroll(-steps * chart()->plotArea().width() / 10.0, 0);
    e->accept();
}

namespace {

QLineSeries* makeSeries(QChart* chart, const QString& name, const QString& objectName, const QColor& colour,
                        qreal width = 1.5)
{
    auto* s = new QLineSeries(chart);
    s->setName(name);
    s->setObjectName(objectName);
    QPen pen(colour);
    pen.setWidthF(width);
    s->setPen(pen);
    s->setUseOpenGL(false);
    chart->addSeries(s);
    return s;
}

// A chart's legend as a label above it that wraps instead of eliding its entries (Qt's legend
// cuts "VLC (axis accelerations)" to "VLC (a…" in a plot a few hundred pixels wide): a coloured
// square and the series' name per entry, entries kept whole.
QLabel* legendLabel(QChart* chart, const QList<QLineSeries*>& series, QWidget* parent, const QString& name)
{
    chart->legend()->hide();
    QStringList entries;
    for (QLineSeries* s : series)
        if (!s->name().isEmpty())
            entries << QStringLiteral("<span style=\"color:%1\">&#9632;</span>&nbsp;%2")
                           .arg(s->pen().color().name(), s->name().toHtmlEscaped().replace(QLatin1Char(' '), QStringLiteral("&nbsp;")));
    auto* label = new QLabel(entries.join(QStringLiteral(" &nbsp; ")), parent);
    label->setObjectName(name);
    label->setTextFormat(Qt::RichText);
    label->setWordWrap(true);
    label->setAlignment(Qt::AlignHCenter);
    return label;
}

// A tab page: the legend above its chart.
QWidget* chartPage(QLabel* legend, QChartView* view, QWidget* parent)
{
    auto* page = new QWidget(parent);
    auto* layout = new QVBoxLayout(page);
    layout->setContentsMargins(0, 2, 0, 0);
    layout->setSpacing(0);
    legend->setParent(page);
    view->setParent(page);
    layout->addWidget(legend);
    layout->addWidget(view, 1);
    return page;
}

// The decimated speeds [mm/s] in the plot's unit (QVector's y times `scale`).
QVector<QPointF> scaledY(QVector<QPointF> points, double scale)
{
    for (QPointF& p : points)
        p.setY(p.y() * scale);
    return points;
}

ClickableChartView* makeView(QChart* chart, QWidget* parent, const QString& name)
{
    auto* v = new ClickableChartView(chart, parent);
    v->setObjectName(name);
    v->setRenderHint(QPainter::Antialiasing);
    v->setRubberBand(QChartView::RectangleRubberBand);
    return v;
}

} // namespace

PlotsPanel::PlotsPanel(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("plotsPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    m_tabs = new QTabWidget(this);
    m_spanCombo = new QComboBox(this);
    m_spanCombo->setObjectName(QStringLiteral("plotSpanCombo"));
    m_spanCombo->addItem(tr("2 s around the selection"), static_cast<int>(Span::Seconds2));
    m_spanCombo->addItem(tr("5 s around the selection"), static_cast<int>(Span::Seconds5));
    m_spanCombo->addItem(tr("20 s around the selection"), static_cast<int>(Span::Seconds20));
    m_spanCombo->addItem(tr("60 s around the selection"), static_cast<int>(Span::Seconds60));
    m_spanCombo->addItem(tr("The selected cutting run"), static_cast<int>(Span::Run));
    m_spanCombo->addItem(tr("The whole program"), static_cast<int>(Span::Whole));
    m_spanCombo->setCurrentIndex(1);
    m_spanCombo->setToolTip(tr("How much of the program the plots show around the selected place (select a line, a move in 3D or a place in a plot)."));
    m_axisCombo = new QComboBox(this);
    m_axisCombo->setObjectName(QStringLiteral("plotAxisCombo"));
    m_axisCombo->addItem(tr("against arc length"));
    m_axisCombo->addItem(tr("against time"));
    m_axisCombo->setToolTip(tr("What the velocity plot's horizontal axis is: the distance along the path, or the time of the motion."));
    auto* corner = new QWidget(this);
    auto* cornerLayout = new QHBoxLayout(corner);
    cornerLayout->setContentsMargins(0, 0, 0, 0);
    cornerLayout->addWidget(m_axisCombo);
    cornerLayout->addWidget(m_spanCombo);
    m_tabs->setCornerWidget(corner, Qt::TopRightCorner);
    m_overview = new OverviewStrip(this);
    layout->addWidget(m_tabs, 1);
    layout->addWidget(m_overview);

    buildVelocityChart();
    buildAccelerationChart();

    connect(m_sAxis, &QValueAxis::rangeChanged, this, [this]() {
        const auto w = arcLengthWindow();
        m_overview->setWindow(w.first, w.second);
        redecimateVelocity();
    });
    connect(m_axisCombo, qOverload<int>(&QComboBox::currentIndexChanged), this, [this]() {
        m_sAxis->setTitleText(againstTime() ? tr("time [s]") : tr("arc length [mm]"));
        applyWindow();
        emit viewChanged();
    });
    connect(m_overview, &OverviewStrip::clickedAt, this, &PlotsPanel::arcLengthClicked);
    connect(m_spanCombo, qOverload<int>(&QComboBox::currentIndexChanged), this, [this]() {
        applyWindow();
        emit viewChanged();
    });
    connect(m_tAxis, &QValueAxis::rangeChanged, this, [this]() { redecimateAcceleration(); });
    connect(m_velocityView, &ClickableChartView::clickedAt, this, [this](QPointF v) {
        if (againstTime())
            emit timeClicked(v.x());
        else
            emit arcLengthClicked(v.x());
    });
    connect(m_accelView, &ClickableChartView::clickedAt, this, [this](QPointF v) { emit timeClicked(v.x()); });
}

void PlotsPanel::buildVelocityChart()
{
    auto* vc = new QChart;
    vc->setTitle(tr("Velocity along the path"));
    m_vlc = makeSeries(vc, tr("VLC (axis accelerations)"), QStringLiteral("vlcSeries"), QColor(150, 150, 150), 1.0);
    m_cap = makeSeries(vc, tr("Speed limit (VLC, feed, chord error)"), QStringLiteral("capSeries"), QColor(230, 140, 40), 1.0);
    m_planned = makeSeries(vc, tr("Planned speed"), QStringLiteral("plannedSeries"), QColor(30, 90, 200), 2.0);
    m_interpolated = makeSeries(vc, tr("At the interpolation points"), QStringLiteral("interpolatedSeries"), QColor(20, 160, 60), 1.0);
    m_original = makeSeries(vc, tr("The program as written (G64 P)"), QStringLiteral("originalSeries"), QColor(150, 60, 170), 1.2);
    {
        QPen pen = m_original->pen();
        pen.setStyle(Qt::DashLine);
        m_original->setPen(pen);
    }
    m_sAxis = new QValueAxis(vc);
    m_sAxis->setTitleText(tr("arc length [mm]"));
    m_vAxis = new QValueAxis(vc);
    m_vAxis->setTitleText(tr("speed [%1]").arg(QStringLiteral("mm/min")));
    vc->addAxis(m_sAxis, Qt::AlignBottom);
    vc->addAxis(m_vAxis, Qt::AlignLeft);
    for (QLineSeries* s : {m_vlc, m_cap, m_planned, m_interpolated, m_original}) {
        s->attachAxis(m_sAxis);
        s->attachAxis(m_vAxis);
    }
    m_selection = makeSeries(vc, tr("Selected place"), QStringLiteral("selectionSeries"), QColor(230, 110, 0), 1.5);
    m_selection->attachAxis(m_sAxis);
    m_selection->attachAxis(m_vAxis);
    vc->setMargins(QMargins(4, 4, 4, 4));
    QLabel* legend = legendLabel(vc, {m_vlc, m_cap, m_planned, m_interpolated, m_original, m_selection}, this,
                                 QStringLiteral("velocityLegend"));
    m_velocityView = makeView(vc, this, QStringLiteral("velocityChart"));
    m_tabs->addTab(chartPage(legend, m_velocityView, this), tr("Velocity"));
}

void PlotsPanel::buildAccelerationChart()
{
    auto* ac = new QChart;
    ac->setTitle(tr("Axis accelerations at the interpolation points"));
    const QColor colours[3] = {QColor(200, 40, 40), QColor(40, 150, 40), QColor(40, 80, 200)};
    const char* names[3] = {"axSeries", "aySeries", "azSeries"};
    const QString labels[3] = {tr("X"), tr("Y"), tr("Z")};
    for (int i = 0; i < 3; ++i)
        m_acc[i] = makeSeries(ac, tr("a%1").arg(labels[i]), QLatin1String(names[i]), colours[i], 1.0);
    for (int i = 0; i < 6; ++i) {
        QColor c = colours[i / 2];
        c.setAlpha(140);
        m_bounds[i] = makeSeries(ac, i % 2 == 0 ? tr("±A%1").arg(labels[i / 2]) : QString(),
                                 QStringLiteral("boundSeries%1").arg(i), c, 1.0);
        QPen pen = m_bounds[i]->pen();
        pen.setStyle(Qt::DashLine);
        m_bounds[i]->setPen(pen);
    }
    m_tAxis = new QValueAxis(ac);
    m_tAxis->setTitleText(tr("time [s]"));
    m_aAxis = new QValueAxis(ac);
    m_aAxis->setTitleText(tr("acceleration [mm/s²]"));
    ac->addAxis(m_tAxis, Qt::AlignBottom);
    ac->addAxis(m_aAxis, Qt::AlignLeft);
    for (QLineSeries* s : m_acc) {
        s->attachAxis(m_tAxis);
        s->attachAxis(m_aAxis);
    }
    for (QLineSeries* s : m_bounds) {
        s->attachAxis(m_tAxis);
        s->attachAxis(m_aAxis);
    }
    // Legend entries for the lower bound lines would repeat the upper ones.
    m_selectionTime = makeSeries(ac, QString(), QStringLiteral("selectionTimeSeries"), QColor(230, 110, 0), 1.5);
    m_selectionTime->attachAxis(m_tAxis);
    m_selectionTime->attachAxis(m_aAxis);
    ac->setMargins(QMargins(4, 4, 4, 4));
    QLabel* legend = legendLabel(ac, {m_acc[0], m_acc[1], m_acc[2], m_bounds[0], m_bounds[2], m_bounds[4]}, this,
                                 QStringLiteral("accelerationLegend"));
    m_accelView = makeView(ac, this, QStringLiteral("accelerationChart"));
    m_tabs->addTab(chartPage(legend, m_accelView, this), tr("Accelerations"));
}

QLineSeries* PlotsPanel::series(const QString& name) const
{
    for (QLineSeries* s : {m_vlc, m_cap, m_planned, m_interpolated, m_original, m_acc[0], m_acc[1], m_acc[2], m_selection, m_selectionTime})
        if (s->objectName() == name)
            return s;
    return nullptr;
}

int PlotsPanel::buckets(const QChartView* view) const
{
    return std::max(200, static_cast<int>(view->chart()->plotArea().width()));
}

void PlotsPanel::clear()
{
    m_outcome.reset();
    m_originalOutcome.reset();
    m_selected = 0;
    for (QLineSeries* s : {m_vlc, m_cap, m_planned, m_interpolated, m_original, m_acc[0], m_acc[1], m_acc[2], m_selection, m_selectionTime})
        s->clear();
    for (QLineSeries* s : m_bounds)
        s->clear();
    m_overview->setProfile(nullptr, nullptr);
}

void PlotsPanel::setOutcome(RunOutcomePtr outcome)
{
    m_outcome = std::move(outcome);
    m_originalOutcome.reset();
    m_originalT.clear();
    if (!m_outcome)
        return clear();
    const auto& in = m_outcome->inspection;
    const double tMax = in.setpoints.t.empty() ? 1.0 : std::max(1e-9, in.setpoints.t.back());
    const geometry::Vec3 A = in.setpoints.bounds;
    // Speeds in the unit the program writes its feeds in.
    const bool inch = m_outcome->result.program.units == gcode::Units::Inch;
    m_speedScale = 60.0 / (inch ? 25.4 : 1.0);
    m_vAxis->setTitleText(tr("speed [%1]").arg(inch ? QStringLiteral("in/min") : QStringLiteral("mm/min")));
    const double aTop = 1.15 * std::max({A.x(), A.y(), A.z(), 1.0});
    m_updating = true;
    m_aAxis->setRange(-aTop, aTop);
    for (int i = 0; i < 3; ++i) {
        m_bounds[2 * i]->replace(QVector<QPointF>{{0.0, A[i]}, {tMax, A[i]}});
        m_bounds[2 * i + 1]->replace(QVector<QPointF>{{0.0, -A[i]}, {tMax, -A[i]}});
    }
    m_updating = false;
    m_overview->setProfile(&in.profile.s, &in.profile.v);
    m_selected = 0;
    applyWindow();
}

double PlotsPanel::seconds(Span span)
{
    switch (span) {
    case Span::Seconds2: return 2.0;
    case Span::Seconds5: return 5.0;
    case Span::Seconds20: return 20.0;
    case Span::Seconds60: return 60.0;
    case Span::Run:
    case Span::Whole: break;
    }
    return 0.0;
}

void PlotsPanel::setOriginal(OriginalOutcomePtr original)
{
    m_originalOutcome = std::move(original);
    m_originalT.clear();
    redecimateVelocity();
}

void PlotsPanel::setSpan(Span span) { m_spanCombo->setCurrentIndex(m_spanCombo->findData(static_cast<int>(span))); }
PlotsPanel::Span PlotsPanel::span() const { return static_cast<Span>(m_spanCombo->currentData().toInt()); }
bool PlotsPanel::againstTime() const { return m_axisCombo->currentIndex() == 1; }
void PlotsPanel::setAgainstTime(bool on) { m_axisCombo->setCurrentIndex(on ? 1 : 0); }

QPair<double, double> PlotsPanel::arcLengthWindow() const
{
    if (!againstTime() || !m_outcome || m_outcome->inspection.fitted.points.empty())
        return {m_sAxis->min(), m_sAxis->max()};
    const auto& f = m_outcome->inspection.fitted;
    return {f.s[pipeline::nearestByTime(f, m_sAxis->min())], f.s[pipeline::nearestByTime(f, m_sAxis->max())]};
}
QPair<double, double> PlotsPanel::timeWindow() const { return {m_tAxis->min(), m_tAxis->max()}; }

void PlotsPanel::centreOn(std::size_t i)
{
    m_selected = i;
    applyWindow();
}

void PlotsPanel::applyWindow()
{
    if (!m_outcome || m_outcome->inspection.fitted.points.empty())
        return;
    const auto& in = m_outcome->inspection;
    const auto& f = in.fitted;
    const std::size_t i = std::min(m_selected, f.points.size() - 1);
    const double tEnd = std::max(1e-9, f.t.back());
    double t0 = 0.0, t1 = tEnd;
    const Span sp = span();
    if (sp == Span::Run && !in.runStarts.empty()) {
        // From the start of the run the place is on to the start of the next.
        const auto next = std::upper_bound(in.runStarts.begin(), in.runStarts.end(), i);
        const std::size_t first = next == in.runStarts.begin() ? 0 : *(next - 1);
        const std::size_t last = next == in.runStarts.end() ? f.points.size() - 1 : *next;
        t0 = f.t[first];
        t1 = f.t[last];
    } else if (sp != Span::Whole) {
        const double w = seconds(sp);
        t0 = std::max(0.0, f.t[i] - 0.5 * w);
        t1 = std::min(tEnd, t0 + w);
        t0 = std::max(0.0, t1 - w);
    }
    double s0 = f.s[pipeline::nearestByTime(f, t0)], s1 = f.s[pipeline::nearestByTime(f, t1)];
    if (!(s1 - s0 > 1e-6)) { // a window with no travel (a dwell): a millimetre either side
        s0 = std::max(0.0, f.s[i] - 1.0);
        s1 = std::min(std::max(f.s.back(), 1e-9), f.s[i] + 1.0);
    }
    if (!(t1 - t0 > 1e-9))
        t1 = t0 + 1e-3;
    // The speed axis to the planned speed in the window, so the VLC does not fill the plot.
    const auto& prof = in.profile;
    const auto a = std::lower_bound(prof.s.begin(), prof.s.end(), s0), b = std::upper_bound(prof.s.begin(), prof.s.end(), s1);
    double vTop = 1.0;
    for (auto it = a; it != b; ++it)
        vTop = std::max(vTop, prof.v[static_cast<std::size_t>(it - prof.s.begin())]);
    m_updating = true;
    if (againstTime())
        m_sAxis->setRange(t0, t1);
    else
        m_sAxis->setRange(s0, s1);
    m_vAxis->setRange(0.0, 1.3 * vTop * m_speedScale);
    m_tAxis->setRange(t0, t1);
    m_updating = false;
    m_overview->setWindow(s0, s1);
    markSelection();
    redecimateVelocity();
    redecimateAcceleration();
}

void PlotsPanel::markSelection()
{
    const auto& f = m_outcome->inspection.fitted;
    const std::size_t i = std::min(m_selected, f.points.size() - 1);
    const double top = m_vAxis->max(), aTop = m_aAxis->max();
    const double x = againstTime() ? f.t[i] : f.s[i];
    m_selection->replace(QVector<QPointF>{{x, 0.0}, {x, top}});
    m_selectionTime->replace(QVector<QPointF>{{f.t[i], -aTop}, {f.t[i], aTop}});
}

void PlotsPanel::redecimateVelocity()
{
    if (m_updating || !m_outcome)
        return;
    const auto& in = m_outcome->inspection;
    const double x0 = m_sAxis->min(), x1 = m_sAxis->max();
    const int n = buckets(m_velocityView);
    const double k = m_speedScale, clip = 1.1 * m_vAxis->max() / k; // speeds are kept in mm/s
    // The profile has one sample per vertex of the fitted path, so its times are the path's.
    const bool time = againstTime();
    const std::vector<double>& x = time ? in.fitted.t : in.profile.s;
    m_vlc->replace(scaledY(decimateMinMax(x, in.profile.vlc, x0, x1, n, clip), k));
    m_cap->replace(scaledY(decimateMinMax(x, in.profile.cap, x0, x1, n, clip), k));
    m_planned->replace(scaledY(decimateMinMax(x, in.profile.v, x0, x1, n, clip), k));
    m_interpolated->replace(
        scaledY(decimateMinMax(time ? in.setpoints.t : in.setpoints.s, in.setpoints.v, x0, x1, n, clip), k));
    const pipeline::VelocityProfile& op = m_originalOutcome ? m_originalOutcome->profile : in.originalProfile;
    if (time && m_originalT.size() != op.s.size()) {
        // The original's samples at the fitted path's time where it has their arc length.
        const auto& f = in.fitted;
        m_originalT.resize(op.s.size());
        for (std::size_t k = 0; k < op.s.size(); ++k)
            m_originalT[k] = f.t.empty() ? 0.0 : f.t[pipeline::nearestByArcLength(f, op.s[k])];
    }
    m_original->replace(scaledY(decimateMinMax(time ? m_originalT : op.s, op.v, x0, x1, n, clip), k));
}

void PlotsPanel::redecimateAcceleration()
{
    if (m_updating || !m_outcome)
        return;
    const auto& sp = m_outcome->inspection.setpoints;
    const double x0 = m_tAxis->min(), x1 = m_tAxis->max();
    const int n = buckets(m_accelView);
    m_acc[0]->replace(decimateMinMax(sp.t, sp.ax, x0, x1, n));
    m_acc[1]->replace(decimateMinMax(sp.t, sp.ay, x0, x1, n));
    m_acc[2]->replace(decimateMinMax(sp.t, sp.az, x0, x1, n));
}

} // namespace sp::ui
