#include "ui/views/program_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>

#include <algorithm>

namespace sp::ui {

ProgramView::ProgramView(QWidget* parent) : QAbstractScrollArea(parent)
{
    setObjectName(QStringLiteral("programView"));
    QFont mono(QStringLiteral("Monospace"));
    mono.setStyleHint(QFont::TypeWriter);
    setFont(mono);
    setFocusPolicy(Qt::StrongFocus);
    viewport()->setBackgroundRole(QPalette::Base);
    viewport()->setAutoFillBackground(true);
}

void ProgramView::setProgramText(const QByteArray& utf8)
{
    m_text = utf8;
    m_starts.clear();
    m_starts.push_back(0);
    m_longest = 0;
    qint64 last = 0;
    for (qint64 i = 0; i < m_text.size(); ++i)
        if (m_text[static_cast<int>(i)] == '\n') {
            m_longest = std::max(m_longest, static_cast<int>(i - last));
            last = i + 1;
            m_starts.push_back(i + 1);
        }
    m_longest = std::max(m_longest, static_cast<int>(m_text.size() - last));
    if (m_starts.size() > 1 && m_starts.back() == m_text.size())
        m_starts.pop_back(); // a final newline ends the last line, it does not start one
    m_current = 0;
    verticalScrollBar()->setValue(0);
    horizontalScrollBar()->setValue(0);
    updateScrollBars();
    viewport()->update();
}

QString ProgramView::lineText(int line) const
{
    if (line < 1 || line > lineCount())
        return {};
    const qint64 a = m_starts[static_cast<std::size_t>(line - 1)];
    qint64 b = line < lineCount() ? m_starts[static_cast<std::size_t>(line)] : m_text.size();
    while (b > a && (m_text[static_cast<int>(b - 1)] == '\n' || m_text[static_cast<int>(b - 1)] == '\r'))
        --b;
    return QString::fromUtf8(m_text.constData() + a, static_cast<int>(b - a));
}

int ProgramView::lineHeight() const { return fontMetrics().height(); }

int ProgramView::gutterWidth() const
{
    int digits = 1;
    for (int n = std::max(1, lineCount()); n >= 10; n /= 10)
        ++digits;
    return 10 + fontMetrics().horizontalAdvance(QLatin1Char('9')) * digits;
}

int ProgramView::visibleLines() const { return std::max(1, viewport()->height() / std::max(1, lineHeight())); }

void ProgramView::updateScrollBars()
{
    verticalScrollBar()->setRange(0, std::max(0, lineCount() - visibleLines()));
    verticalScrollBar()->setPageStep(visibleLines());
    const int textWidth = fontMetrics().horizontalAdvance(QLatin1Char('M')) * (m_longest + 2);
    horizontalScrollBar()->setRange(0, std::max(0, gutterWidth() + textWidth - viewport()->width()));
    horizontalScrollBar()->setPageStep(viewport()->width());
}

void ProgramView::resizeEvent(QResizeEvent* e)
{
    QAbstractScrollArea::resizeEvent(e);
    updateScrollBars();
}

void ProgramView::paintEvent(QPaintEvent*)
{
    QPainter p(viewport());
    const int h = lineHeight();
    const int first = verticalScrollBar()->value() + 1;
    const int gutter = gutterWidth();
    const int dx = horizontalScrollBar()->value();
    const int ascent = fontMetrics().ascent();
    p.fillRect(QRect(0, 0, gutter, viewport()->height()), palette().alternateBase());
    for (int i = 0; i <= visibleLines(); ++i) {
        const int line = first + i;
        if (line > lineCount())
            break;
        const int y = i * h;
        if (line == m_current)
            p.fillRect(QRect(gutter, y, viewport()->width() - gutter, h), QColor(255, 220, 150));
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(QRect(0, y, gutter - 6, h), Qt::AlignRight | Qt::AlignVCenter, QString::number(line));
        p.setPen(palette().color(QPalette::Text));
        p.setClipRect(QRect(gutter, 0, viewport()->width() - gutter, viewport()->height()));
        p.drawText(gutter + 4 - dx, y + ascent, lineText(line));
        p.setClipping(false);
    }
}

void ProgramView::setCurrent(int line, bool notify)
{
    line = std::clamp(line, 1, std::max(1, lineCount()));
    if (lineCount() == 0)
        return;
    m_current = line;
    const int top = verticalScrollBar()->value() + 1;
    if (line < top)
        verticalScrollBar()->setValue(line - 1);
    else if (line >= top + visibleLines())
        verticalScrollBar()->setValue(line - visibleLines());
    viewport()->update();
    if (notify)
        emit lineSelected(line);
}

void ProgramView::selectLine(int line)
{
    if (line < 1 || line > lineCount())
        return;
    verticalScrollBar()->setValue(std::max(0, line - 1 - visibleLines() / 2));
    setCurrent(line, false);
}

QPoint ProgramView::linePosition(int line)
{
    const int top = verticalScrollBar()->value() + 1;
    if (line < top || line >= top + visibleLines())
        verticalScrollBar()->setValue(std::max(0, line - 1 - visibleLines() / 2));
    const int row = line - (verticalScrollBar()->value() + 1);
    return QPoint(gutterWidth() + 20, row * lineHeight() + lineHeight() / 2);
}

void ProgramView::mousePressEvent(QMouseEvent* e)
{
    if (e->button() != Qt::LeftButton || lineCount() == 0)
        return;
    const int line = verticalScrollBar()->value() + 1 + e->pos().y() / lineHeight();
    if (line <= lineCount())
        setCurrent(line, true);
}

void ProgramView::keyPressEvent(QKeyEvent* e)
{
    const int page = visibleLines();
    switch (e->key()) {
    case Qt::Key_Up: setCurrent(m_current - 1, true); break;
    case Qt::Key_Down: setCurrent(m_current + 1, true); break;
    case Qt::Key_PageUp: setCurrent(m_current - page, true); break;
    case Qt::Key_PageDown: setCurrent(m_current + page, true); break;
    case Qt::Key_Home: setCurrent(1, true); break;
    case Qt::Key_End: setCurrent(lineCount(), true); break;
    default: QAbstractScrollArea::keyPressEvent(e); return;
    }
}

} // namespace sp::ui
