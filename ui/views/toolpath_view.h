#pragma once
/// @file The 3D toolpath view: the original G01 polyline, the fitted path coloured by planned
/// speed, by element type or by deviation from the program, rapids (thin, dashed, dim), the
/// stops, breaking and feature points, in vertex buffers (one draw call per layer).
/// Orbit (left drag), pan (right or middle drag), zoom (wheel), standard views, picking.

#include "core/pipeline/inspection.h"

#include <QMatrix4x4>
#include <QOpenGLBuffer>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLWidget>
#include <QVector3D>

#include <memory>
#include <vector>

namespace sp::ui {

class ColourLegend;

class ToolpathView : public QOpenGLWidget, protected QOpenGLFunctions {
    Q_OBJECT
public:
    enum class Layer { Original, Fitted, Rapids, Markers, Stops };
    enum class StandardView { Top, Front, Side, Iso };
    /// What the fitted path's colour shows: the planned speed (scaled to the plan's own range),
    /// the element type (spline, arc, line, blend, passed through) or the distance from the
    /// program's G1 moves (0 to the tolerance).
    enum class ColourMode { Speed, Element, Deviation };

    explicit ToolpathView(QWidget* parent = nullptr);
    ~ToolpathView() override;

    /// Shows a run (the data is shared, not copied); nullptr clears the view.
    void setInspection(std::shared_ptr<const pipeline::Inspection> inspection,
                       std::vector<geometry::Vec3> breakingPoints,
                       std::vector<geometry::Vec3> featurePoints);
    void setColourMode(ColourMode mode);
    ColourMode colourMode() const { return m_colourMode; }
    /// The fitting tolerance the deviation colours run up to [mm].
    void setTolerance(double mm);
    /// The colour the fitted path's vertex `i` is drawn in (tests).
    QVector3D fittedColour(std::size_t i) const;
    /// Top view for a planar program (the Z extent of the cutting moves that go more across
    /// than down, so not plunges and retracts, within 5% of their XY extent), else isometric;
    /// fitted to the window.
    void resetCamera();
    bool isPlanar() const;
    void setLayerVisible(Layer layer, bool visible);
    bool layerVisible(Layer layer) const;
    void setStandardView(StandardView view);
    void fitToView();
    /// Highlights the moves of source line `line` (0: none).
    void highlightLine(std::uint32_t line);
    /// Puts the cursor marker at a point (from a plot), or hides it.
    void showMarker(const geometry::Vec3& p);
    void hideMarker();

    /// The source line of the move nearest the widget position within `pixels`, or 0.
    std::uint32_t pickLine(const QPoint& pos, double pixels = 8.0) const;
    std::size_t segmentCount() const { return m_segments; }
    std::uint32_t highlightedLine() const { return m_highlightLine; }
    /// Where a point appears in the widget [px].
    QPointF project(const geometry::Vec3& p) const;
    bool glReady() const { return m_glReady; }
    /// The legend's words (title, labels), empty when hidden (tests).
    QString legendText() const;
    /// Vertices the fitted or original layer draws at the current zoom (level of detail), and
    /// as sampled (tests).
    int drawnVertices(Layer layer) const;
    int sampledVertices(Layer layer) const;

signals:
    void linePicked(std::uint32_t line);

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;

private:
    struct Batch {
        QOpenGLBuffer buffer{QOpenGLBuffer::VertexBuffer};
        int vertices = 0;
    };
    /// A line layer at three levels of detail: as sampled, and merged to steps of 1/2048 and
    /// 1/512 of the toolpath's extent; the coarsest whose step is at most a pixel is drawn.
    static constexpr int kLevels = 3;
    struct LodBatch {
        Batch level[kLevels];
        float step[kLevels] = {0.0f, 0.0f, 0.0f}; ///< [mm]
    };
    int levelFor(const LodBatch& b) const;
    void upload();
    void uploadHighlight();
    void drawBatch(Batch& b, GLenum mode, float pointSize = 1.0f, float depthBias = 0.0f);
    QMatrix4x4 viewProjection() const;
    void updateLegend();

    std::shared_ptr<const pipeline::Inspection> m_data;
    std::vector<geometry::Vec3> m_breaks, m_features;
    bool m_dirty = false, m_highlightDirty = false, m_glReady = false;
    std::unique_ptr<QOpenGLShaderProgram> m_program;
    LodBatch m_original, m_fitted;
    Batch m_rapids, m_markers, m_stops, m_highlight, m_cursor;
    // Breaking and feature points are off at first: on a dense program they cover the part.
    bool m_show[5] = {true, true, true, false, true};
    ColourMode m_colourMode = ColourMode::Speed;
    double m_tolerance = 0.01;
    std::uint32_t m_highlightLine = 0;
    bool m_hasMarker = false;
    geometry::Vec3 m_marker = geometry::Vec3::Zero();
    std::size_t m_segments = 0;
    ColourLegend* m_legend = nullptr;

    // Camera: orthographic, looking at m_target from yaw/pitch, m_scale mm per pixel.
    QVector3D m_target;
    float m_yaw = -45.0f, m_pitch = 35.0f, m_scale = 0.1f;
    QPoint m_lastPos, m_pressPos;
    Qt::MouseButton m_dragButton = Qt::NoButton;
    QVector3D m_boundsMin, m_boundsMax;
};

/// The speed colour map (blue → cyan → green → yellow → red) at f ∈ [0, 1].
QVector3D speedColour(float f);
/// The colour of an element type (ColourMode::Element).
QVector3D elementColour(pipeline::ElementKind kind);

} // namespace sp::ui
