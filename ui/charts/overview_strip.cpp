#include "ui/charts/overview_strip.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace sp::ui {

namespace {
constexpr int kMargin = 4; // px either side, so the ends of the program can be clicked
} // namespace

OverviewStrip::OverviewStrip(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("overviewStrip"));
    setMinimumHeight(40);
    setMaximumHeight(72);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setToolTip(tr("The planned speed of the whole program; the band is what the plots show. Click to go there."));
}

void OverviewStrip::setProfile(const std::vector<double>* s, const std::vector<double>* v)
{
    m_s = s;
    m_v = v;
    m_columnsWidth = -1;
    m_sMax = 1.0;
    m_vMax = 1.0;
    if (m_s && m_v && !m_s->empty()) {
        m_sMax = std::max(1e-9, m_s->back());
        for (double x : *m_v)
            if (std::isfinite(x))
                m_vMax = std::max(m_vMax, x);
    }
    update();
}

void OverviewStrip::setWindow(double s0, double s1)
{
    m_w0 = s0;
    m_w1 = s1;
    update();
}

int OverviewStrip::xAt(double s) const
{
    const int w = std::max(1, width() - 2 * kMargin);
    return kMargin + static_cast<int>(std::lround(s / m_sMax * w));
}

double OverviewStrip::arcLengthAt(int x) const
{
    const int w = std::max(1, width() - 2 * kMargin);
    return std::clamp(static_cast<double>(x - kMargin) / w, 0.0, 1.0) * m_sMax;
}

QRect OverviewStrip::windowRect() const
{
    const int a = xAt(m_w0), b = std::max(a + 2, xAt(m_w1)); // at least 3 px, so a short window shows
    return QRect(a, 0, b - a + 1, height());
}

void OverviewStrip::computeColumns(int w)
{
    // Min and max of the speed per pixel column, once per profile and width: the strip is
    // repainted at every move of the selection, and a long program has millions of samples.
    m_lo.assign(static_cast<std::size_t>(w) + 1, INFINITY);
    m_hi.assign(static_cast<std::size_t>(w) + 1, -INFINITY);
    for (std::size_t i = 0; i < m_s->size(); ++i) {
        const auto c = static_cast<std::size_t>(std::clamp(static_cast<int>((*m_s)[i] / m_sMax * w), 0, w));
        m_lo[c] = std::min(m_lo[c], (*m_v)[i]);
        m_hi[c] = std::max(m_hi[c], (*m_v)[i]);
    }
    m_columnsWidth = w;
}

void OverviewStrip::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(250, 250, 252));
    const int w = std::max(1, width() - 2 * kMargin), h = height() - 2;
    if (m_s && m_v && !m_s->empty()) {
        if (m_columnsWidth != w)
            computeColumns(w);
        p.setPen(QColor(30, 90, 200));
        for (int c = 0; c <= w; ++c)
            if (std::isfinite(m_lo[static_cast<std::size_t>(c)])) {
                const int y0 = h - static_cast<int>(m_hi[static_cast<std::size_t>(c)] / m_vMax * (h - 2));
                const int y1 = h - static_cast<int>(m_lo[static_cast<std::size_t>(c)] / m_vMax * (h - 2));
                p.drawLine(kMargin + c, y0, kMargin + c, y1);
            }
    }
    const QRect r = windowRect();
    p.fillRect(r, QColor(255, 140, 0, 70));
    p.setPen(QPen(QColor(230, 110, 0), 1.5));
    p.drawRect(r.adjusted(0, 0, -1, -1));
    p.setPen(QColor(180, 180, 190));
    p.drawRect(rect().adjusted(0, 0, -1, -1));
}

void OverviewStrip::mousePressEvent(QMouseEvent* e)
{
    if (e->button() == Qt::LeftButton)
        emit clickedAt(arcLengthAt(e->pos().x()));
}

void OverviewStrip::mouseMoveEvent(QMouseEvent* e)
{
    if (e->buttons() & Qt::LeftButton)
        emit clickedAt(arcLengthAt(e->pos().x()));
}

} // namespace sp::ui
