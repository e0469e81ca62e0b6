#include "ui/views/toolpath_view.h"

#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace sp::ui {

namespace {

const char* kVertexShader = R"(
attribute vec3 position;
attribute vec3 colour;
uniform mat4 mvp;
uniform float pointSize;
uniform float depthBias;
varying vec3 vColour;
void main() {
    gl_Position = mvp * vec4(position, 1.0);
    gl_Position.z += depthBias * gl_Position.w;
    gl_PointSize = pointSize;
    vColour = colour;
})";

const char* kFragmentShader = R"(
varying vec3 vColour;
void main() { gl_FragColor = vec4(vColour, 1.0); })";

struct Vertex {
    float x, y, z, r, g, b;
};

/// Replaces a batch's vertex buffer with `v`.
template <class Batch>
void fill(Batch& b, const std::vector<Vertex>& v)
{
    b.buffer.bind();
    b.buffer.allocate(v.data(), static_cast<int>(v.size() * sizeof(Vertex)));
    b.buffer.release();
    b.vertices = static_cast<int>(v.size());
}

void push(std::vector<Vertex>& v, const geometry::Vec3& p, const QVector3D& c)
{
    v.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()), c.x(), c.y(), c.z()});
}

const QVector3D kOriginalColour(0.55f, 0.55f, 0.6f);
const QVector3D kRapidColour(0.82f, 0.7f, 0.86f); // dim: on a raster program they would hide the part
const QVector3D kStopColour(0.75f, 0.0f, 0.05f);
const QVector3D kBreakColour(1.0f, 0.2f, 0.1f);
const QVector3D kFeatureColour(0.5f, 0.5f, 0.58f);
const QVector3D kHighlightColour(1.0f, 0.55f, 0.0f);

} // namespace

QVector3D speedColour(float f)
{
    f = std::clamp(f, 0.0f, 1.0f);
    const QVector3D stops[] = {{0.15f, 0.25f, 0.9f}, {0.0f, 0.75f, 0.9f}, {0.1f, 0.8f, 0.2f},
                               {0.95f, 0.85f, 0.1f}, {0.9f, 0.15f, 0.1f}};
    const float x = f * 4.0f;
    const int i = std::min(3, static_cast<int>(x));
    const float t = x - static_cast<float>(i);
    return stops[i] * (1.0f - t) + stops[i + 1] * t;
}

QVector3D elementColour(pipeline::ElementKind kind)
{
    switch (kind) {
    case pipeline::ElementKind::Spline: return {0.15f, 0.35f, 0.85f};
    case pipeline::ElementKind::Arc: return {0.05f, 0.65f, 0.25f};
    case pipeline::ElementKind::Line: return {0.95f, 0.55f, 0.05f};
    case pipeline::ElementKind::Blend: return {0.85f, 0.1f, 0.55f};
    case pipeline::ElementKind::PassedThrough: return {0.3f, 0.3f, 0.3f};
    case pipeline::ElementKind::Rapid: return kRapidColour;
    }
    return kOriginalColour;
}

/// The legend of the fitted path's colours: a gradient with its range, or the element types.
/// A plain child widget over the GL view (raster painted, so no text is drawn through the GL
/// paint engine).
class ColourLegend : public QWidget {
public:
    explicit ColourLegend(QWidget* parent) : QWidget(parent)
    {
        setObjectName(QStringLiteral("colourLegend"));
        setAttribute(Qt::WA_TransparentForMouseEvents);
        resize(150, 190);
    }
    void showGradient(const QString& title, const QString& top, const QString& middle, const QString& bottom)
    {
        m_title = title;
        m_labels = QStringList{top, middle, bottom};
        m_entries.clear();
        update();
    }
    void showEntries(const QString& title, QVector<QPair<QVector3D, QString>> entries)
    {
        m_title = title;
        m_entries = std::move(entries);
        update();
    }
    QString text() const
    {
        QStringList parts{m_title};
        for (const auto& e : m_entries)
            parts << e.second;
        return m_entries.isEmpty() ? (parts + m_labels).join(QLatin1Char(' ')) : parts.join(QLatin1Char(' '));
    }

protected:
    void paintEvent(QPaintEvent*) override
    {
        QPainter p(this);
        p.fillRect(rect(), QColor(255, 255, 255, 200));
        p.setPen(Qt::black);
        if (!m_entries.isEmpty()) {
            int y = 10;
            for (const auto& e : m_entries) {
                p.fillRect(8, y, 16, 10, QColor::fromRgbF(e.first.x(), e.first.y(), e.first.z()));
                p.drawText(30, y + 10, e.second);
                y += 20;
            }
            p.drawText(8, y + 12, m_title);
            return;
        }
        const int x = 8, y = 10, w = 16, h = 140;
        for (int i = 0; i < h; ++i) {
            const QVector3D c = speedColour(1.0f - static_cast<float>(i) / static_cast<float>(h - 1));
            p.setPen(QColor::fromRgbF(c.x(), c.y(), c.z()));
            p.drawLine(x, y + i, x + w, y + i);
        }
        p.setPen(Qt::black);
        p.drawRect(x, y, w, h);
        if (m_labels.size() == 3) {
            p.drawText(x + w + 6, y + 10, m_labels[0]);
            p.drawText(x + w + 6, y + h / 2 + 4, m_labels[1]);
            p.drawText(x + w + 6, y + h, m_labels[2]);
        }
        p.drawText(x, y + h + 18, m_title);
    }

private:
    QString m_title;
    QStringList m_labels;
    QVector<QPair<QVector3D, QString>> m_entries;
};

namespace {

/// A rapid move as dashes of `dash` mm with gaps of the same length.
void pushDashed(std::vector<Vertex>& v, const geometry::Vec3& a, const geometry::Vec3& b, double dash)
{
    const double len = (b - a).norm();
    if (!(len > 0.0))
        return;
    const geometry::Vec3 d = (b - a) / len;
    for (double s = 0.0; s < len; s += 2.0 * dash) {
        push(v, a + s * d, kRapidColour);
        push(v, a + std::min(len, s + dash) * d, kRapidColour);
    }
}

/// Lines (pairs of vertices) merged along each chain until a merged line is `step` long or the
/// colour changes: a coarser picture of the same path for a zoomed-out view.
std::vector<Vertex> mergeLines(const std::vector<Vertex>& lines, float step)
{
    std::vector<Vertex> out;
    out.reserve(lines.size() / 2);
    auto same = [](const Vertex& a, const Vertex& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
    auto sameColour = [](const Vertex& a, const Vertex& b) { return a.r == b.r && a.g == b.g && a.b == b.b; };
    auto far = [step](const Vertex& a, const Vertex& b) {
        const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
        return dx * dx + dy * dy + dz * dz >= step * step;
    };
    Vertex anchor{}, end{};
    bool open = false, pending = false;
    for (std::size_t i = 0; i + 1 < lines.size(); i += 2) {
        const Vertex& p = lines[i];
        const Vertex& q = lines[i + 1];
        if (!open || !same(p, end)) { // a new chain
            if (pending)
                out.push_back(anchor), out.push_back(end);
            anchor = p;
            open = true;
            pending = false;
        }
        end = q;
        pending = true;
        if (far(anchor, q) || !sameColour(anchor, q)) {
            out.push_back(anchor);
            out.push_back(q);
            anchor = q;
            pending = false;
        }
    }
    if (pending)
        out.push_back(anchor), out.push_back(end);
    return out;
}

} // namespace

ToolpathView::ToolpathView(QWidget* parent) : QOpenGLWidget(parent)
{
    setObjectName(QStringLiteral("toolpathView"));
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
    m_legend = new ColourLegend(this);
    m_legend->move(8, 8);
    m_legend->hide();
}

ToolpathView::~ToolpathView()
{
    if (!m_glReady)
        return;
    makeCurrent();
    for (Batch* b : {&m_rapids, &m_markers, &m_stops, &m_highlight, &m_cursor})
        b->buffer.destroy();
    for (LodBatch* l : {&m_original, &m_fitted})
        for (Batch& b : l->level)
            b.buffer.destroy();
    m_program.reset();
    doneCurrent();
}

void ToolpathView::setInspection(std::shared_ptr<const pipeline::Inspection> inspection,
                                 std::vector<geometry::Vec3> breakingPoints,
                                 std::vector<geometry::Vec3> featurePoints)
{
    m_data = std::move(inspection);
    m_breaks = std::move(breakingPoints);
    m_features = std::move(featurePoints);
    m_segments = 0;
    m_boundsMin = m_boundsMax = QVector3D();
    if (m_data) {
        bool first = true;
        for (std::size_t i = 0; i < m_data->original.points.size(); ++i) {
            const auto& p = m_data->original.points[i];
            const QVector3D q(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
            if (first) {
                m_boundsMin = m_boundsMax = q;
                first = false;
            }
            m_boundsMin = QVector3D(std::min(m_boundsMin.x(), q.x()), std::min(m_boundsMin.y(), q.y()), std::min(m_boundsMin.z(), q.z()));
            m_boundsMax = QVector3D(std::max(m_boundsMax.x(), q.x()), std::max(m_boundsMax.y(), q.y()), std::max(m_boundsMax.z(), q.z()));
            if (m_data->original.kind[i] != pipeline::ToolpathSamples::StripStart)
                ++m_segments;
        }
    }
    m_highlightLine = 0;
    m_hasMarker = false;
    m_dirty = m_highlightDirty = true;
    updateLegend();
    update();
}

bool ToolpathView::isPlanar() const
{
    if (!m_data)
        return false;
    const auto& f = m_data->fitted;
    QVector3D lo, hi;
    bool first = true;
    for (std::size_t i = 1; i < f.points.size(); ++i) {
        // Cutting moves in the plane: plunges and retracts do not make a program 3D.
        const geometry::Vec3 d = f.points[i] - f.points[i - 1];
        if (f.kind[i] != pipeline::ToolpathSamples::Feed || std::abs(d.z()) >= std::hypot(d.x(), d.y()))
            continue;
        const QVector3D q(static_cast<float>(f.points[i].x()), static_cast<float>(f.points[i].y()), static_cast<float>(f.points[i].z()));
        if (first)
            lo = hi = q, first = false;
        lo = QVector3D(std::min(lo.x(), q.x()), std::min(lo.y(), q.y()), std::min(lo.z(), q.z()));
        hi = QVector3D(std::max(hi.x(), q.x()), std::max(hi.y(), q.y()), std::max(hi.z(), q.z()));
    }
    const QVector3D e = hi - lo;
    return !first && e.z() <= 0.05f * std::hypot(e.x(), e.y());
}

void ToolpathView::resetCamera()
{
    setStandardView(isPlanar() ? StandardView::Top : StandardView::Iso);
    fitToView();
}

void ToolpathView::setColourMode(ColourMode mode)
{
    m_colourMode = mode;
    m_dirty = true;
    updateLegend();
    update();
}

void ToolpathView::setTolerance(double mm)
{
    m_tolerance = mm;
    m_dirty = true;
    updateLegend();
    update();
}

QVector3D ToolpathView::fittedColour(std::size_t i) const
{
    const auto& f = m_data->fitted;
    switch (m_colourMode) {
    case ColourMode::Element:
        return elementColour(static_cast<pipeline::ElementKind>(f.element[i]));
    case ColourMode::Deviation:
        return speedColour(static_cast<float>(f.deviation[i] / std::max(1e-9, m_tolerance)));
    case ColourMode::Speed:
        break;
    }
    const float lo = m_data->minSpeed, range = std::max(1e-6f, m_data->maxSpeed - m_data->minSpeed);
    return speedColour((f.speed[i] - lo) / range);
}

void ToolpathView::setLayerVisible(Layer layer, bool visible)
{
    m_show[static_cast<int>(layer)] = visible;
    updateLegend();
    update();
}

bool ToolpathView::layerVisible(Layer layer) const { return m_show[static_cast<int>(layer)]; }

void ToolpathView::setStandardView(StandardView view)
{
    switch (view) {
    case StandardView::Top: m_yaw = 0.0f; m_pitch = 90.0f; break;
    case StandardView::Front: m_yaw = 0.0f; m_pitch = 0.0f; break;
    case StandardView::Side: m_yaw = -90.0f; m_pitch = 0.0f; break;
    case StandardView::Iso: m_yaw = -45.0f; m_pitch = 35.264f; break;
    }
    update();
}

void ToolpathView::fitToView()
{
    m_target = 0.5f * (m_boundsMin + m_boundsMax);
    const float extent = std::max(1.0f, (m_boundsMax - m_boundsMin).length());
    const float pixels = static_cast<float>(std::max(50, std::min(width(), height())));
    m_scale = 1.1f * extent / pixels;
    update();
}

void ToolpathView::highlightLine(std::uint32_t line)
{
    m_highlightLine = line;
    m_highlightDirty = true;
    update();
}

void ToolpathView::showMarker(const geometry::Vec3& p)
{
    m_marker = p;
    m_hasMarker = true;
    m_highlightDirty = true;
    update();
}

void ToolpathView::hideMarker()
{
    m_hasMarker = false;
    m_highlightDirty = true;
    update();
}

QMatrix4x4 ToolpathView::viewProjection() const
{
    QMatrix4x4 view;
    // Z up: pitch about X (camera above the XY plane), then yaw about Z.
    view.rotate(-90.0f + m_pitch, 1.0f, 0.0f, 0.0f);
    view.rotate(m_yaw, 0.0f, 0.0f, 1.0f);
    view.translate(-m_target);
    QMatrix4x4 proj;
    const float w = 0.5f * m_scale * static_cast<float>(std::max(1, width()));
    const float h = 0.5f * m_scale * static_cast<float>(std::max(1, height()));
    const float depth = std::max(10.0f, 4.0f * (m_boundsMax - m_boundsMin).length());
    proj.ortho(-w, w, -h, h, -depth, depth);
    return proj * view;
}

void ToolpathView::initializeGL()
{
    initializeOpenGLFunctions();
    m_program = std::make_unique<QOpenGLShaderProgram>();
    m_program->addShaderFromSourceCode(QOpenGLShader::Vertex, kVertexShader);
    m_program->addShaderFromSourceCode(QOpenGLShader::Fragment, kFragmentShader);
    m_program->bindAttributeLocation("position", 0);
    m_program->bindAttributeLocation("colour", 1);
    m_glReady = m_program->link();
    for (Batch* b : {&m_rapids, &m_markers, &m_stops, &m_highlight, &m_cursor})
        b->buffer.create();
    for (LodBatch* l : {&m_original, &m_fitted})
        for (Batch& b : l->level)
            b.buffer.create();
    m_dirty = m_highlightDirty = true;
}

void ToolpathView::resizeGL(int, int) {}

void ToolpathView::upload()
{
    std::vector<Vertex> original, fitted, rapids, markers, stops;
    if (m_data) {
        const auto& o = m_data->original;
        const double dash = std::max(1e-3, 0.005 * static_cast<double>((m_boundsMax - m_boundsMin).length()));
        for (std::size_t i = 1; i < o.points.size(); ++i) {
            if (o.kind[i] == pipeline::ToolpathSamples::StripStart)
                continue;
            if (o.kind[i] == pipeline::ToolpathSamples::Rapid) {
                pushDashed(rapids, o.points[i - 1], o.points[i], dash);
                continue;
            }
            push(original, o.points[i - 1], kOriginalColour);
            push(original, o.points[i], kOriginalColour);
        }
        const auto& f = m_data->fitted;
        for (std::size_t i = 1; i < f.points.size(); ++i) {
            if (f.kind[i] != pipeline::ToolpathSamples::Feed)
                continue;
            // A segment takes the colour of its end, so an element's first segment has its type.
            push(fitted, f.points[i - 1], m_colourMode == ColourMode::Element ? fittedColour(i) : fittedColour(i - 1));
            push(fitted, f.points[i], fittedColour(i));
        }
        for (const auto& p : m_breaks)
            push(markers, p, kBreakColour);
        for (const auto& p : m_features)
            push(markers, p, kFeatureColour);
        for (const std::size_t i : m_data->stops)
            push(stops, f.points[i], kStopColour);
    }
    const float extent = std::max(1e-3f, (m_boundsMax - m_boundsMin).length());
    for (auto [lod, lines] : {std::pair<LodBatch*, const std::vector<Vertex>*>{&m_original, &original}, {&m_fitted, &fitted}}) {
        fill(lod->level[0], *lines);
        for (int k = 1; k < kLevels; ++k) {
            lod->step[k] = extent / static_cast<float>(2048 >> (2 * (k - 1)));
            fill(lod->level[k], mergeLines(*lines, lod->step[k]));
        }
    }
    fill(m_rapids, rapids);
    fill(m_markers, markers);
    fill(m_stops, stops);
    m_dirty = false;
}

void ToolpathView::uploadHighlight()
{
    std::vector<Vertex> h, c;
    if (m_data && m_highlightLine != 0) {
        const auto& o = m_data->original;
        for (std::size_t i = 1; i < o.points.size(); ++i)
            if (o.line[i] == m_highlightLine && o.kind[i] != pipeline::ToolpathSamples::StripStart) {
                push(h, o.points[i - 1], kHighlightColour);
                push(h, o.points[i], kHighlightColour);
            }
    }
    if (m_hasMarker)
        push(c, m_marker, QVector3D(0.0f, 0.0f, 0.0f));
    fill(m_highlight, h);
    fill(m_cursor, c);
    m_highlightDirty = false;
}

void ToolpathView::drawBatch(Batch& b, GLenum mode, float pointSize, float depthBias)
{
    if (b.vertices == 0)
        return;
    b.buffer.bind();
    m_program->setUniformValue("pointSize", pointSize);
    m_program->setUniformValue("depthBias", depthBias);
    m_program->enableAttributeArray(0);
    m_program->enableAttributeArray(1);
    m_program->setAttributeBuffer(0, GL_FLOAT, 0, 3, sizeof(Vertex));
    m_program->setAttributeBuffer(1, GL_FLOAT, 3 * sizeof(float), 3, sizeof(Vertex));
    glDrawArrays(mode, 0, b.vertices);
    m_program->disableAttributeArray(0);
    m_program->disableAttributeArray(1);
    b.buffer.release();
}

void ToolpathView::paintGL()
{
    glClearColor(0.97f, 0.97f, 0.98f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!m_glReady)
        return;
    if (m_dirty)
        upload();
    if (m_highlightDirty)
        uploadHighlight();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);
    m_program->bind();
    m_program->setUniformValue("mvp", viewProjection());
    // The program's polyline a little behind (0.1% of the depth range): where the fit lies on
    // it, within the tolerance, the fit's colours win; zoomed in, both show side by side.
    if (m_show[static_cast<int>(Layer::Fitted)])
        drawBatch(m_fitted.level[levelFor(m_fitted)], GL_LINES);
    if (m_show[static_cast<int>(Layer::Original)])
        drawBatch(m_original.level[levelFor(m_original)], GL_LINES, 1.0f, 0.002f);
    if (m_show[static_cast<int>(Layer::Rapids)])
        drawBatch(m_rapids, GL_LINES);
    if (m_show[static_cast<int>(Layer::Markers)])
        drawBatch(m_markers, GL_POINTS, 3.0f);
    if (m_show[static_cast<int>(Layer::Stops)])
        drawBatch(m_stops, GL_POINTS, 5.0f);
    glDisable(GL_DEPTH_TEST);
    glLineWidth(3.0f);
    drawBatch(m_highlight, GL_LINES);
    glLineWidth(1.0f);
    drawBatch(m_cursor, GL_POINTS, 10.0f);
    m_program->release();
}

int ToolpathView::levelFor(const LodBatch& b) const
{
    // The coarsest level whose merged lines are at most a pixel long.
    int k = 0;
    while (k + 1 < kLevels && b.step[k + 1] > 0.0f && b.step[k + 1] <= m_scale)
        ++k;
    return k;
}

int ToolpathView::drawnVertices(Layer layer) const
{
    const LodBatch& b = layer == Layer::Original ? m_original : m_fitted;
    return b.level[levelFor(b)].vertices;
}

int ToolpathView::sampledVertices(Layer layer) const
{
    return (layer == Layer::Original ? m_original : m_fitted).level[0].vertices;
}

void ToolpathView::updateLegend()
{
    const bool show = m_data && m_show[static_cast<int>(Layer::Fitted)];
    m_legend->setVisible(show);
    if (!show)
        return;
    const QLocale loc;
    switch (m_colourMode) {
    case ColourMode::Speed: {
        // mm/min, as machinists read feeds
        const double lo = m_data->minSpeed * 60.0, hi = m_data->maxSpeed * 60.0;
        m_legend->showGradient(tr("planned feed"), tr("%1 mm/min").arg(loc.toString(hi, 'f', 0)),
                               loc.toString(0.5 * (lo + hi), 'f', 0), loc.toString(lo, 'f', 0));
        break;
    }
    case ColourMode::Deviation:
        m_legend->showGradient(tr("deviation"), tr("%1 mm").arg(loc.toString(m_tolerance, 'g', 4)),
                               loc.toString(0.5 * m_tolerance, 'g', 4), QStringLiteral("0"));
        break;
    case ColourMode::Element:
        m_legend->showEntries(tr("fitted as"), {{elementColour(pipeline::ElementKind::Spline), tr("spline")},
                                                {elementColour(pipeline::ElementKind::Arc), tr("arc")},
                                                {elementColour(pipeline::ElementKind::Line), tr("line")},
                                                {elementColour(pipeline::ElementKind::Blend), tr("blend")},
                                                {elementColour(pipeline::ElementKind::PassedThrough), tr("as written")}});
        break;
    }
    m_legend->update();
}

QString ToolpathView::legendText() const { return m_legend->isVisible() ? m_legend->text() : QString(); }

QPointF ToolpathView::project(const geometry::Vec3& p) const
{
    const QVector3D n = viewProjection().map(QVector3D(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
    return QPointF((n.x() + 1.0) * 0.5 * width(), (1.0 - n.y()) * 0.5 * height());
}

std::uint32_t ToolpathView::pickLine(const QPoint& pos, double pixels) const
{
    if (!m_data)
        return 0;
    const QMatrix4x4 m = viewProjection();
    const double W = width(), H = height();
    auto screen = [&](const geometry::Vec3& p) {
        const QVector3D n = m.map(QVector3D(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
        return QPointF((n.x() + 1.0) * 0.5 * W, (1.0 - n.y()) * 0.5 * H);
    };
    const auto& o = m_data->original;
    double best = pixels * pixels;
    std::uint32_t line = 0;
    const QPointF c(pos);
    QPointF prev;
    for (std::size_t i = 0; i < o.points.size(); ++i) {
        const QPointF q = screen(o.points[i]);
        if (i > 0 && o.kind[i] != pipeline::ToolpathSamples::StripStart) {
            const QPointF d = q - prev;
            const double len2 = QPointF::dotProduct(d, d);
            double t = len2 > 0 ? QPointF::dotProduct(c - prev, d) / len2 : 0.0;
            t = std::clamp(t, 0.0, 1.0);
            const QPointF e = prev + t * d - c;
            const double dist2 = QPointF::dotProduct(e, e);
            if (dist2 < best) {
                best = dist2;
                line = o.line[i];
            }
        }
        prev = q;
    }
    return line;
}

void ToolpathView::mousePressEvent(QMouseEvent* e)
{
    m_lastPos = m_pressPos = e->pos();
    m_dragButton = e->button();
}

void ToolpathView::mouseMoveEvent(QMouseEvent* e)
{
    const QPoint d = e->pos() - m_lastPos;
    m_lastPos = e->pos();
    if (m_dragButton == Qt::LeftButton) {
        m_yaw += 0.4f * static_cast<float>(d.x());
        m_pitch = std::clamp(m_pitch + 0.4f * static_cast<float>(d.y()), -90.0f, 90.0f);
    } else if (m_dragButton == Qt::RightButton || m_dragButton == Qt::MiddleButton) {
        // Move the target in the view plane by the drag, in mm.
        const QMatrix4x4 inv = viewProjection().inverted();
        const QVector3D a = inv.map(QVector3D(0, 0, 0));
        const QVector3D b = inv.map(QVector3D(2.0f * static_cast<float>(d.x()) / std::max(1, width()),
                                              -2.0f * static_cast<float>(d.y()) / std::max(1, height()), 0));
        m_target -= b - a;
    }
    update();
}

void ToolpathView::mouseReleaseEvent(QMouseEvent* e)
{
    if (e->button() == Qt::LeftButton && (e->pos() - m_pressPos).manhattanLength() < 4) {
        const std::uint32_t line = pickLine(e->pos());
        if (line != 0) {
            highlightLine(line);
            emit linePicked(line);
        }
    }
    m_dragButton = Qt::NoButton;
}

void ToolpathView::wheelEvent(QWheelEvent* e)
{
    const float steps = static_cast<float>(e->angleDelta().y()) / 120.0f;
    m_scale *= std::pow(0.85f, steps);
    update();
}

} // namespace sp::ui
