#include "ui/views/toolpath_view.h"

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
varying vec3 vColour;
void main() {
    gl_Position = mvp * vec4(position, 1.0);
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
const QVector3D kRapidColour(0.9f, 0.3f, 0.9f);
const QVector3D kBreakColour(1.0f, 0.2f, 0.1f);
const QVector3D kFeatureColour(0.35f, 0.35f, 0.4f);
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

/// The speed legend: a plain child widget over the GL view (raster painted, so no text is
/// drawn through the GL paint engine).
class SpeedLegend : public QWidget {
public:
    explicit SpeedLegend(QWidget* parent) : QWidget(parent)
    {
        setObjectName(QStringLiteral("speedLegend"));
        setAttribute(Qt::WA_TransparentForMouseEvents);
        resize(130, 190);
    }
    void setMaximum(double mmPerMin)
    {
        m_max = mmPerMin;
        update();
    }

protected:
    void paintEvent(QPaintEvent*) override
    {
        QPainter p(this);
        p.fillRect(rect(), QColor(255, 255, 255, 200));
        const int x = 8, y = 10, w = 16, h = 140;
        for (int i = 0; i < h; ++i) {
            const QVector3D c = speedColour(1.0f - static_cast<float>(i) / static_cast<float>(h - 1));
            p.setPen(QColor::fromRgbF(c.x(), c.y(), c.z()));
            p.drawLine(x, y + i, x + w, y + i);
        }
        p.setPen(Qt::black);
        p.drawRect(x, y, w, h);
        p.drawText(x + w + 6, y + 10, ToolpathView::tr("%1 mm/min").arg(m_max, 0, 'f', 0));
        p.drawText(x + w + 6, y + h / 2 + 4, QString::number(m_max / 2, 'f', 0));
        p.drawText(x + w + 6, y + h, QStringLiteral("0"));
        p.drawText(x, y + h + 18, ToolpathView::tr("planned feed"));
    }

private:
    double m_max = 0.0;
};

ToolpathView::ToolpathView(QWidget* parent) : QOpenGLWidget(parent)
{
    setObjectName(QStringLiteral("toolpathView"));
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
    m_legend = new SpeedLegend(this);
    m_legend->move(8, 8);
    m_legend->hide();
}

ToolpathView::~ToolpathView()
{
    if (!m_glReady)
        return;
    makeCurrent();
    for (Batch* b : {&m_original, &m_fitted, &m_rapids, &m_markers, &m_highlight, &m_cursor})
        b->buffer.destroy();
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
    fitToView();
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
    for (Batch* b : {&m_original, &m_fitted, &m_rapids, &m_markers, &m_highlight, &m_cursor})
        b->buffer.create();
    m_dirty = m_highlightDirty = true;
}

void ToolpathView::resizeGL(int, int) {}

void ToolpathView::upload()
{
    std::vector<Vertex> original, fitted, rapids, markers;
    if (m_data) {
        const auto& o = m_data->original;
        for (std::size_t i = 1; i < o.points.size(); ++i) {
            if (o.kind[i] == pipeline::ToolpathSamples::StripStart)
                continue;
            auto& into = o.kind[i] == pipeline::ToolpathSamples::Rapid ? rapids : original;
            const QVector3D c = o.kind[i] == pipeline::ToolpathSamples::Rapid ? kRapidColour : kOriginalColour;
            push(into, o.points[i - 1], c);
            push(into, o.points[i], c);
        }
        const auto& f = m_data->fitted;
        const float vmax = std::max(1e-6f, m_data->maxSpeed);
        for (std::size_t i = 1; i < f.points.size(); ++i) {
            if (f.kind[i] != pipeline::ToolpathSamples::Feed)
                continue;
            push(fitted, f.points[i - 1], speedColour(f.speed[i - 1] / vmax));
            push(fitted, f.points[i], speedColour(f.speed[i] / vmax));
        }
        for (const auto& p : m_breaks)
            push(markers, p, kBreakColour);
        for (const auto& p : m_features)
            push(markers, p, kFeatureColour);
    }
    fill(m_original, original);
    fill(m_fitted, fitted);
    fill(m_rapids, rapids);
    fill(m_markers, markers);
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

void ToolpathView::drawBatch(Batch& b, GLenum mode, float pointSize)
{
    if (b.vertices == 0)
        return;
    b.buffer.bind();
    m_program->setUniformValue("pointSize", pointSize);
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
    if (m_show[static_cast<int>(Layer::Original)])
        drawBatch(m_original, GL_LINES);
    if (m_show[static_cast<int>(Layer::Rapids)])
        drawBatch(m_rapids, GL_LINES);
    if (m_show[static_cast<int>(Layer::Fitted)])
        drawBatch(m_fitted, GL_LINES);
    if (m_show[static_cast<int>(Layer::Markers)])
        drawBatch(m_markers, GL_POINTS, 3.0f);
    glDisable(GL_DEPTH_TEST);
    glLineWidth(3.0f);
    drawBatch(m_highlight, GL_LINES);
    glLineWidth(1.0f);
    drawBatch(m_cursor, GL_POINTS, 10.0f);
    m_program->release();
}

void ToolpathView::updateLegend()
{
    const bool show = m_data && m_show[static_cast<int>(Layer::Fitted)];
    m_legend->setVisible(show);
    if (show)
        m_legend->setMaximum(m_data->maxSpeed * 60.0); // mm/min, as machinists read feeds
}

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
