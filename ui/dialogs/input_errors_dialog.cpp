#include "ui/dialogs/input_errors_dialog.h"

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

namespace sp::ui {

InputErrorsDialog::InputErrorsDialog(const QString& file, const util::Error& error, QWidget* parent) : QDialog(parent)
{
    setObjectName(QStringLiteral("inputErrorsDialog"));
    setWindowTitle(tr("Input errors"));
    auto* layout = new QVBoxLayout(this);
    auto* head = new QLabel(tr("%1 could not be read:").arg(QFileInfo(file).fileName()), this);
    layout->addWidget(head);
    m_list = new QListWidget(this);
    m_list->setObjectName(QStringLiteral("errorList"));
    if (error.diagnostics.empty())
        m_list->addItem(QString::fromStdString(error.message));
    for (const auto& d : error.diagnostics) {
        QString text = d.line > 0 ? tr("line %1, column %2: %3").arg(d.line).arg(d.column).arg(QString::fromStdString(d.message))
                                  : QString::fromStdString(d.message);
        auto* item = new QListWidgetItem(text, m_list);
        item->setData(Qt::UserRole, static_cast<int>(d.line));
    }
    layout->addWidget(m_list);
    auto* box = new QDialogButtonBox(QDialogButtonBox::Close, this);
    layout->addWidget(box);
    connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto go = [this](QListWidgetItem* item) {
        const int line = item->data(Qt::UserRole).toInt();
        if (line > 0)
            emit lineActivated(line);
    };
    connect(m_list, &QListWidget::itemClicked, this, go);
    connect(m_list, &QListWidget::itemActivated, this, go);
    resize(560, 300);
}

} // namespace sp::ui
