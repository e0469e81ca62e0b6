#include "ui/dialogs/machine_profile_dialog.h"

#include "ui/option_ranges.h"

#include "core/util/file_io.h"
#include "core/util/tolerances.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>

namespace sp::ui {

std::vector<machine::MachineProfile> MachineProfileDialog::presets()
{
    std::vector<machine::MachineProfile> out;
    machine::MachineProfile mill; // the defaults
    out.push_back(mill);
    machine::MachineProfile router;
    router.name = "hobby router";
    router.acceleration = {800.0, 800.0, 400.0};
    router.velocity = {100.0, 100.0, 50.0};
    router.maxFeed = 3000.0 / util::kSecondsPerMinute;
    router.rapidFeed = 5000.0 / util::kSecondsPerMinute;
    out.push_back(router);
    machine::MachineProfile hsc;
    hsc.name = "high-speed mill";
    hsc.acceleration = {8000.0, 8000.0, 5000.0};
    hsc.velocity = {500.0, 500.0, 400.0};
    hsc.maxFeed = 20000.0 / util::kSecondsPerMinute;
    hsc.rapidFeed = 40000.0 / util::kSecondsPerMinute;
    out.push_back(hsc);
    return out;
}

QDoubleSpinBox* MachineProfileDialog::spin(const QString& name, double min, double max, int decimals,
                                           const QString& suffix)
{
    auto* s = new QDoubleSpinBox(this);
    s->setObjectName(name);
    s->setRange(min, max);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    return s;
}

MachineProfileDialog::MachineProfileDialog(const machine::MachineProfile& profile, QWidget* parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("machineProfileDialog"));
    setWindowTitle(tr("Machine profile"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    m_presets = new QComboBox(this);
    m_presets->setObjectName(QStringLiteral("presetCombo"));
    m_presets->addItem(tr("(choose a preset)"));
    for (const auto& p : presets())
        m_presets->addItem(QString::fromStdString(p.name));
    form->addRow(tr("Preset"), m_presets);
    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("profileName"));
    form->addRow(tr("Name"), m_name);
    const char* axes[3] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i) {
        m_acc[i] = spin(QStringLiteral("acc%1").arg(QLatin1String(axes[i])), 0.0, 0.0, 1, tr(" mm/s²"));
        setOptionRange(m_acc[i], "acc");
        form->addRow(tr("Acceleration %1").arg(QLatin1String(axes[i])), m_acc[i]);
    }
    for (int i = 0; i < 3; ++i) {
        m_vel[i] = spin(QStringLiteral("vel%1").arg(QLatin1String(axes[i])), 0.1, 1e6, 1, tr(" mm/s"));
        form->addRow(tr("Velocity %1").arg(QLatin1String(axes[i])), m_vel[i]);
    }
    m_feed = spin(QStringLiteral("feed"), 0.0, 0.0, 0, tr(" mm/min"));
    setOptionRange(m_feed, "feed");
    form->addRow(tr("Maximum feed"), m_feed);
    m_rapid = spin(QStringLiteral("rapid"), 1.0, 1e7, 0, tr(" mm/min"));
    form->addRow(tr("Rapid feed"), m_rapid);
    m_period = spin(QStringLiteral("period"), 0.0, 0.0, 3, tr(" ms"));
    setOptionRange(m_period, "period");
    form->addRow(tr("Sampling period"), m_period);
    m_chord = spin(QStringLiteral("chord"), 0.0, 0.0, 4, tr(" mm"));
    setOptionRange(m_chord, "chord-error");
    form->addRow(tr("Interpolation chord tolerance"), m_chord);
    m_alpha = spin(QStringLiteral("alpha"), 0.0, 0.0, 2, QString());
    setOptionRange(m_alpha, "alpha");
    form->addRow(tr("α (curvature breaks)"), m_alpha);
    m_break = spin(QStringLiteral("breakLength"), 0.0, 0.0, 2, tr(" mm"));
    setOptionRange(m_break, "break-length");
    form->addRow(tr("Break length"), m_break);
    layout->addLayout(form);
    m_problem = new QLabel(this);
    m_problem->setObjectName(QStringLiteral("profileProblem"));
    m_problem->setStyleSheet(QStringLiteral("color: #b00000"));
    m_problem->setWordWrap(true);
    layout->addWidget(m_problem);

    auto* files = new QHBoxLayout;
    auto* load = new QPushButton(tr("Load…"), this);
    load->setObjectName(QStringLiteral("loadProfileButton"));
    auto* save = new QPushButton(tr("Save…"), this);
    save->setObjectName(QStringLiteral("saveProfileButton"));
    files->addWidget(load);
    files->addWidget(save);
    files->addStretch(1);
    layout->addLayout(files);
    auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    layout->addWidget(box);

    connect(box, &QDialogButtonBox::accepted, this, &MachineProfileDialog::accept);
    connect(box, &QDialogButtonBox::rejected, this, &MachineProfileDialog::reject);
    connect(m_presets, qOverload<int>(&QComboBox::activated), this, [this](int index) {
        const auto all = presets();
        if (index >= 1 && index <= static_cast<int>(all.size()))
            setProfile(all[static_cast<std::size_t>(index - 1)]);
    });
    connect(load, &QPushButton::clicked, this, [this]() {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load machine profile"), QString(),
                                                          tr("Machine profiles (*.json)"));
        QString error;
        if (!path.isEmpty() && !loadFile(path, &error))
            QMessageBox::warning(this, tr("Machine profile"), error);
    });
    connect(save, &QPushButton::clicked, this, [this]() {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save machine profile"), QString(),
                                                          tr("Machine profiles (*.json)"));
        QString error;
        if (!path.isEmpty() && !saveFile(path, &error))
            QMessageBox::warning(this, tr("Machine profile"), error);
    });
    setProfile(profile);
}

void MachineProfileDialog::setProfile(const machine::MachineProfile& p)
{
    m_name->setText(QString::fromStdString(p.name));
    for (int i = 0; i < 3; ++i) {
        m_acc[i]->setValue(p.acceleration[i]);
        m_vel[i]->setValue(p.velocity[i]);
    }
    m_feed->setValue(p.maxFeed * util::kSecondsPerMinute);
    m_rapid->setValue(p.rapidFeed * util::kSecondsPerMinute);
    m_period->setValue(p.period * 1e3);
    m_chord->setValue(p.chordError);
    m_alpha->setValue(p.alpha);
    m_break->setValue(p.breakLength);
    m_problem->clear();
}

machine::MachineProfile MachineProfileDialog::profile() const
{
    machine::MachineProfile p;
    p.name = m_name->text().toStdString();
    for (int i = 0; i < 3; ++i) {
        p.acceleration[i] = m_acc[i]->value();
        p.velocity[i] = m_vel[i]->value();
    }
    p.maxFeed = m_feed->value() / util::kSecondsPerMinute;
    p.rapidFeed = m_rapid->value() / util::kSecondsPerMinute;
    p.period = m_period->value() * 1e-3;
    p.chordError = m_chord->value();
    p.alpha = m_alpha->value();
    p.breakLength = m_break->value();
    return p;
}

bool MachineProfileDialog::loadFile(const QString& path, QString* error)
{
    auto p = pipeline::readCheckedMachineProfile(path.toStdString());
    if (!p) {
        const auto& e = p.error();
        QString text = QString::fromStdString(e.message);
        for (const auto& d : e.diagnostics)
            text += QLatin1Char('\n') + QString::fromStdString(d.format());
        if (error)
            *error = text;
        return false;
    }
    setProfile(*p);
    return true;
}

bool MachineProfileDialog::saveFile(const QString& path, QString* error) const
{
    auto w = util::writeFileAtomically(path.toStdString(), machine::machineProfileToJson(profile()));
    if (!w && error)
        *error = QString::fromStdString(w.error().message);
    return w.ok();
}

void MachineProfileDialog::accept()
{
    const std::string problems = profile().validate();
    if (!problems.empty()) {
        m_problem->setText(QString::fromStdString(problems));
        return;
    }
    QDialog::accept();
}

} // namespace sp::ui
