#pragma once
/// @file The overview strip under the plots: the planned speed of the whole program against arc
/// length, min/max per pixel column, with the plots' window marked. A click or drag on it moves
/// the selection there.

#include <QWidget>

#include <vector>

namespace sp::ui {

class OverviewStrip : public QWidget {
    Q_OBJECT
public:
    explicit OverviewStrip(QWidget* parent = nullptr);

    /// The planned speed v [mm/s] at arc lengths s [mm] (sorted); empty clears the strip. The
    /// vectors must outlive the strip's use of them (they belong to the run's inspection).
    void setProfile(const std::vector<double>* s, const std::vector<double>* v);
    /// The window the plots show [mm of arc length].
    void setWindow(double s0, double s1);
    double windowStart() const { return m_w0; }
    double windowEnd() const { return m_w1; }
    /// Where the window is drawn [px].
    QRect windowRect() const;
    QSize sizeHint() const override { return {400, 56}; }

signals:
    void clickedAt(double s);

protected:
    void paintEvent(QPaintEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;

private:
    double arcLengthAt(int x) const;
    int xAt(double s) const;
    void computeColumns(int width);

    const std::vector<double>* m_s = nullptr;
    const std::vector<double>* m_v = nullptr;
    double m_sMax = 1.0, m_vMax = 1.0;
    double m_w0 = 0.0, m_w1 = 0.0;
    std::vector<double> m_lo, m_hi; ///< the speed's min and max per pixel column
    int m_columnsWidth = -1;        ///< the width they were made for (−1: none)
};

} // namespace sp::ui
