#pragma once
/// @file The plots of paper Figs. 5–7: the VLC, the speed cap, the planned speed and the speed
/// realised at the interpolation points against arc length; per-axis accelerations against time
/// with their bounds. Rubber-band zoom (right click zooms out), wheel pans, decimated to the
/// pixel width on every range change; a click reports the place so the 3D view can show it.

#include "ui/models/pipeline_runner.h"

#include <QTabWidget>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

namespace sp::ui {

/// A chart view that reports plain clicks (not drags) in value coordinates and pans on wheel.
class ClickableChartView : public QtCharts::QChartView {
    Q_OBJECT
public:
    using QtCharts::QChartView::QChartView;
signals:
    void clickedAt(QPointF value);
protected:
    void mousePressEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
private:
    QPoint m_press;
};

class PlotsPanel : public QTabWidget {
    Q_OBJECT
public:
    explicit PlotsPanel(QWidget* parent = nullptr);

    void setOutcome(RunOutcomePtr outcome);
    void clear();

    /// Series by object name (tests): "vlcSeries", "capSeries", "plannedSeries",
    /// "interpolatedSeries", "axSeries", "aySeries", "azSeries".
    QtCharts::QLineSeries* series(const QString& name) const;
    QtCharts::QChartView* velocityView() const { return m_velocityView; }
    QtCharts::QChartView* accelerationView() const { return m_accelView; }

signals:
    /// A click on the velocity plot (arc length [mm]) or the acceleration plot (time [s]).
    void arcLengthClicked(double s);
    void timeClicked(double t);

private:
    void redecimateVelocity();
    void redecimateAcceleration();
    int buckets(const QtCharts::QChartView* view) const;

    RunOutcomePtr m_outcome;
    ClickableChartView* m_velocityView;
    ClickableChartView* m_accelView;
    QtCharts::QValueAxis* m_sAxis;
    QtCharts::QValueAxis* m_vAxis;
    QtCharts::QValueAxis* m_tAxis;
    QtCharts::QValueAxis* m_aAxis;
    QtCharts::QLineSeries* m_vlc;
    QtCharts::QLineSeries* m_cap;
    QtCharts::QLineSeries* m_planned;
    QtCharts::QLineSeries* m_interpolated;
    QtCharts::QLineSeries* m_acc[3];
    QtCharts::QLineSeries* m_bounds[6];
    bool m_updating = false;
};

} // namespace sp::ui
