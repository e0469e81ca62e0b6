#pragma once
/// @file The plots of paper Figs. 5–7: the VLC, the speed cap, the planned speed and the speed
/// realised at the interpolation points against arc length, beside the original program's
/// speed under the same planner; per-axis accelerations against time
/// with their bounds. Both show a window around the selected place (a few seconds of motion,
/// one cutting run, or the whole program), with an overview strip of the whole program under
/// them. Rubber-band zoom (right click zooms out), wheel pans, decimated to the pixel width on
/// every range change; a click reports the place so the other views can show it.

#include "ui/models/pipeline_runner.h"

#include <QTabWidget>
#include <QWidget>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

class QComboBox;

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

class OverviewStrip;

class PlotsPanel : public QWidget {
    Q_OBJECT
public:
    /// How much of the program the plots show around the selected place.
    enum class Span { Seconds2, Seconds5, Seconds20, Seconds60, Run, Whole };
    /// The length of a span of seconds [s] (0 for Run and Whole).
    static double seconds(Span span);

    explicit PlotsPanel(QWidget* parent = nullptr);

    /// A new run: the plots show the window at its start.
    void setOutcome(RunOutcomePtr outcome);
    /// The original program's planned speed, once planned (null: none yet).
    void setOriginal(OriginalOutcomePtr original);
    void clear();

    /// Centres both plots on vertex `i` of the fitted path (ToolpathSamples) and marks it.
    void centreOn(std::size_t i);
    void setSpan(Span span);
    Span span() const;
    /// The window shown: arc length [mm] (the velocity plot's, or its times' on the path) and
    /// time [s] (the accelerations').
    QPair<double, double> arcLengthWindow() const;
    /// The velocity plot against time instead of arc length.
    bool againstTime() const;
    void setAgainstTime(bool on);
    QPair<double, double> timeWindow() const;
    OverviewStrip* overview() const { return m_overview; }
    QTabWidget* tabs() const { return m_tabs; }

    /// Series by object name (tests): "vlcSeries", "capSeries", "plannedSeries",
    /// "interpolatedSeries", "originalSeries", "axSeries", "aySeries", "azSeries", "selectionSeries",
    /// "selectionTimeSeries".
    QtCharts::QLineSeries* series(const QString& name) const;
    QtCharts::QChartView* velocityView() const { return m_velocityView; }
    QtCharts::QChartView* accelerationView() const { return m_accelView; }

signals:
    /// A click on the velocity plot (arc length [mm]) or the acceleration plot (time [s]).
    void arcLengthClicked(double s);
    void timeClicked(double t);
    /// The span or the velocity plot's axis was changed by the user (the window keeps them).
    void viewChanged();

private:
    void redecimateVelocity();
    void redecimateAcceleration();
    int buckets(const QtCharts::QChartView* view) const;
    void buildVelocityChart();
    void buildAccelerationChart();
    void applyWindow();
    void markSelection();

    RunOutcomePtr m_outcome;
    OriginalOutcomePtr m_originalOutcome;
    std::size_t m_selected = 0; ///< vertex of the fitted path the window is centred on
    QTabWidget* m_tabs;
    QComboBox* m_spanCombo;
    QComboBox* m_axisCombo;
    std::vector<double> m_originalT; ///< the original's samples' times on the fitted path
    OverviewStrip* m_overview;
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
    QtCharts::QLineSeries* m_original; ///< the program as written, planned blended
    QtCharts::QLineSeries* m_acc[3];
    QtCharts::QLineSeries* m_bounds[6];
    QtCharts::QLineSeries* m_selection;
    QtCharts::QLineSeries* m_selectionTime;
    bool m_updating = false;
    double m_speedScale = 60.0; ///< plotted speed per mm/s: mm/min, or in/min for inch programs
};

} // namespace sp::ui
