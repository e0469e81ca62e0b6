#pragma once
/// @file The program text with line numbers. Selecting a line (cursor) reports it; the main
/// window highlights that line's moves in 3D, and a pick in 3D selects the line here.

#include <QPlainTextEdit>

namespace sp::ui {

class ProgramView : public QPlainTextEdit {
    Q_OBJECT
public:
    explicit ProgramView(QWidget* parent = nullptr);

    void setProgramText(const QString& text);
    /// Moves the cursor to the 1-based `line` and highlights it, without emitting lineSelected.
    void selectLine(int line);
    int currentLine() const;

signals:
    void lineSelected(int line);

protected:
    void resizeEvent(QResizeEvent* e) override;

private:
    friend class LineNumberArea;
    int numberAreaWidth() const;
    void paintNumbers(QPaintEvent* e);
    void updateNumberArea(const QRect& rect, int dy);
    void highlightCurrent();

    QWidget* m_numbers;
    bool m_programmatic = false;
};

} // namespace sp::ui
