#pragma once
/// @file Machine profile editor: per-axis bounds, feeds, period, tolerances; built-in presets;
/// load and save the profile JSON (format "splinepost-machine").

#include "core/machine/machine_profile.h"

#include <QDialog>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace sp::ui {

class MachineProfileDialog : public QDialog {
    Q_OBJECT
public:
    explicit MachineProfileDialog(const machine::MachineProfile& profile, QWidget* parent = nullptr);

    machine::MachineProfile profile() const;
    void setProfile(const machine::MachineProfile& profile);

    /// The built-in presets, by name.
    static std::vector<machine::MachineProfile> presets();

    /// Loads a profile file into the fields; false (and the message in `error`) when it fails.
    bool loadFile(const QString& path, QString* error);
    bool saveFile(const QString& path, QString* error) const;

    void accept() override;

private:
    QDoubleSpinBox* spin(const QString& name, double min, double max, int decimals, const QString& suffix);

    QComboBox* m_presets;
    QLineEdit* m_name;
    QDoubleSpinBox* m_acc[3];
    QDoubleSpinBox* m_vel[3];
    QDoubleSpinBox* m_feed;
    QDoubleSpinBox* m_rapid;
    QDoubleSpinBox* m_period;
    QDoubleSpinBox* m_chord;
    QDoubleSpinBox* m_alpha;
    QDoubleSpinBox* m_break;
    QLabel* m_problem;
};

} // namespace sp::ui
