#pragma once
/// @file The errors of an input that did not read: one row per located message; activating a
/// row goes to its line in the program view.

#include "core/util/error.h"

#include <QDialog>

class QListWidget;

namespace sp::ui {

class InputErrorsDialog : public QDialog {
    Q_OBJECT
public:
    InputErrorsDialog(const QString& file, const util::Error& error, QWidget* parent = nullptr);
    QListWidget* list() const { return m_list; }

signals:
    void lineActivated(int line);

private:
    QListWidget* m_list;
};

} // namespace sp::ui
