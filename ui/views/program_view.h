#pragma once
/// @file The program text with line numbers, drawn line by line from the text itself (a
/// million-line program costs its bytes plus 8 per line, and opens at once). Clicking or moving
/// to a line reports it; the main window highlights that line's moves in 3D, and a pick in 3D
/// selects the line here.

#include <QAbstractScrollArea>
#include <QByteArray>

#include <vector>

namespace sp::ui {

class ProgramView : public QAbstractScrollArea {
    Q_OBJECT
public:
    explicit ProgramView(QWidget* parent = nullptr);

    void setProgramText(const QByteArray& utf8);
    void setProgramText(const QString& text) { setProgramText(text.toUtf8()); }
    int lineCount() const { return static_cast<int>(m_starts.size()); }
    QString lineText(int line) const; ///< 1-based

    /// Makes `line` (1-based) current and scrolls it into the middle, without emitting lineSelected.
    void selectLine(int line);
    int currentLine() const { return m_current; }
    /// Where line `line` is drawn in the viewport (its middle), scrolling it into view first.
    QPoint linePosition(int line);

signals:
    void lineSelected(int line);

protected:
    void paintEvent(QPaintEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;

private:
    int lineHeight() const;
    int gutterWidth() const;
    int visibleLines() const;
    void updateScrollBars();
    void setCurrent(int line, bool notify);

    QByteArray m_text;
    std::vector<qint64> m_starts; ///< byte offset of each line
    int m_longest = 0;            ///< bytes in the longest line
    int m_current = 0;            ///< 1-based, 0 = none
};

} // namespace sp::ui
