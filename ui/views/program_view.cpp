#include "ui/views/program_view.h"

#include <QPainter>
#include <QTextBlock>

namespace sp::ui {

class LineNumberArea : public QWidget {
public:
    explicit LineNumberArea(ProgramView* view) : QWidget(view), m_view(view) {}
    QSize sizeHint() const override { return QSize(m_view->numberAreaWidth(), 0); }

protected:
    void paintEvent(QPaintEvent* e) override { m_view->paintNumbers(e); }

private:
    ProgramView* m_view;
};

ProgramView::ProgramView(QWidget* parent) : QPlainTextEdit(parent), m_numbers(new LineNumberArea(this))
{
    setObjectName(QStringLiteral("programView"));
    setReadOnly(true);
    setLineWrapMode(QPlainTextEdit::NoWrap);
    QFont mono(QStringLiteral("Monospace"));
    mono.setStyleHint(QFont::TypeWriter);
    setFont(mono);
    connect(this, &QPlainTextEdit::blockCountChanged, this, [this]() { setViewportMargins(numberAreaWidth(), 0, 0, 0); });
    connect(this, &QPlainTextEdit::updateRequest, this, &ProgramView::updateNumberArea);
    connect(this, &QPlainTextEdit::cursorPositionChanged, this, [this]() {
        highlightCurrent();
        if (!m_programmatic)
            emit lineSelected(currentLine());
    });
    setViewportMargins(numberAreaWidth(), 0, 0, 0);
}

void ProgramView::setProgramText(const QString& text)
{
    m_programmatic = true;
    setPlainText(text);
    m_programmatic = false;
}

void ProgramView::selectLine(int line)
{
    const QTextBlock block = document()->findBlockByNumber(line - 1);
    if (!block.isValid())
        return;
    m_programmatic = true;
    QTextCursor c(block);
    c.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
    setTextCursor(c);
    centerCursor();
    m_programmatic = false;
}

int ProgramView::currentLine() const { return textCursor().blockNumber() + 1; }

int ProgramView::numberAreaWidth() const
{
    int digits = 1;
    for (int n = std::max(1, blockCount()); n >= 10; n /= 10)
        ++digits;
    return 8 + fontMetrics().horizontalAdvance(QLatin1Char('9')) * digits;
}

void ProgramView::resizeEvent(QResizeEvent* e)
{
    QPlainTextEdit::resizeEvent(e);
    const QRect cr = contentsRect();
    m_numbers->setGeometry(QRect(cr.left(), cr.top(), numberAreaWidth(), cr.height()));
}

void ProgramView::updateNumberArea(const QRect& rect, int dy)
{
    if (dy != 0)
        m_numbers->scroll(0, dy);
    else
        m_numbers->update(0, rect.y(), m_numbers->width(), rect.height());
}

void ProgramView::paintNumbers(QPaintEvent* e)
{
    QPainter p(m_numbers);
    p.fillRect(e->rect(), palette().alternateBase());
    QTextBlock block = firstVisibleBlock();
    int top = qRound(blockBoundingGeometry(block).translated(contentOffset()).top());
    int bottom = top + qRound(blockBoundingRect(block).height());
    p.setPen(palette().color(QPalette::PlaceholderText));
    while (block.isValid() && top <= e->rect().bottom()) {
        if (block.isVisible() && bottom >= e->rect().top())
            p.drawText(0, top, m_numbers->width() - 4, fontMetrics().height(), Qt::AlignRight,
                       QString::number(block.blockNumber() + 1));
        block = block.next();
        top = bottom;
        bottom = top + qRound(blockBoundingRect(block).height());
    }
}

void ProgramView::highlightCurrent()
{
    QTextEdit::ExtraSelection sel;
    sel.format.setBackground(QColor(255, 220, 150));
    sel.format.setProperty(QTextFormat::FullWidthSelection, true);
    sel.cursor = textCursor();
    sel.cursor.clearSelection();
    setExtraSelections({sel});
}

} // namespace sp::ui
