#pragma once
/// @file The main window wires the panels together; each panel owns its widgets.

#include "ui/app_settings.h"
#include "ui/models/pipeline_runner.h"

#include <QList>
#include <QMainWindow>

class QLabel;
class QMenu;
class QSplitter;
class QToolBar;

namespace sp::ui {

class FittingPanel;
class PlotsPanel;
class ProgramView;
class ToolpathView;
class InputErrorsDialog;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a program or a mesh and runs the pipeline on it.
    void openFile(const QString& path);
    /// Re-runs the current file with the panel's settings and the machine profile.
    void rerun();
    void exportDialog();
    void editMachineProfile();
    void openToolTable();

    RunOutcomePtr outcome() const { return m_outcome; }
    /// The original program of the run shown, planned (null until originalPlanned).
    OriginalOutcomePtr original() const { return m_original; }
    PipelineRunner* runner() const { return m_runner; }
    FittingPanel* fittingPanel() const { return m_fitting; }
    PlotsPanel* plotsPanel() const { return m_plots; }
    ProgramView* programView() const { return m_program; }
    ToolpathView* toolpathView() const { return m_view; }
    InputErrorsDialog* errorsDialog() const { return m_errors; }
    const machine::MachineProfile& machineProfile() const { return m_profile; }
    void setMachineProfile(const machine::MachineProfile& profile);
    /// The pipeline options the window runs with (the CLI's defaults plus the panel and profile).
    pipeline::PipelineOptions currentOptions() const;

    /// Moves the selection to vertex `i` of the fitted path (pipeline::ToolpathSamples) in all
    /// three views: the program's line, the 3D marker and the plots' window.
    void selectPlace(std::size_t i);
    /// Selects source line `line` as a click on it in the program would.
    void selectLine(int line);
    /// The selected vertex of the fitted path (npos: none).
    std::size_t selectedPlace() const { return m_selected; }
    /// Navigation: the next or previous stop or cutting run after the selection, and the
    /// slowest place that is not a stop. False (and the selection kept) where there is none.
    enum class Go { NextStop, PreviousStop, NextRun, PreviousRun, Slowest };
    bool go(Go where);

    /// The bundled sample program (installed share folder, else the source tree).
    static QString samplePath();

signals:
    void runFinished();
    /// The run failed: its located messages, one per line (what the dialog shows).
    void runFailed(const QString& reason);
    /// The original program of the run shown is planned and its numbers and speed shown.
    void originalPlanned();

protected:
    void showEvent(QShowEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;
    void closeEvent(QCloseEvent* e) override;
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;

private:
    void buildActions();
    void onFinished(RunOutcomePtr outcome);
    void onFailed(const util::Error& error, const QString& path);
    void updateRecentMenu();
    void showStatus();
    void buildViewMenu(QMenu* view, QToolBar* tools);
    void buildGoMenu();
    /// The first vertex of the fitted path that stands for source line `line` (or a later one).
    std::size_t placeOfLine(std::uint32_t line) const;
    /// Marks a place in the 3D view and the plots (the program's selection is the caller's).
    void showPlace(std::size_t i);

    AppSettings m_settings;
    machine::MachineProfile m_profile;
    gcode::ToolTable m_tools;        ///< File ▸ Tool table: the diameters G41/G42 take
    bool m_keepCompensation = false; ///< File ▸ Keep compensation for the controller
    QString m_path;
    QString m_cameraPath; ///< the file the 3D camera was last set up for
    std::size_t m_selected = static_cast<std::size_t>(-1);
    double m_selectedS = 0.0; ///< its arc length, to find the place again after a re-run
    RunOutcomePtr m_outcome;
    OriginalOutcomePtr m_original;
    PipelineRunner* m_runner;
    FittingPanel* m_fitting;
    PlotsPanel* m_plots;
    QList<QSplitter*> m_splitters; ///< their sizes are kept in the settings
    bool m_splitterRestored = false; ///< sizes from the settings, or dragged (else fitted to the window)
    void fitProgramPanel();
    ProgramView* m_program;
    ToolpathView* m_view;
    InputErrorsDialog* m_errors = nullptr;
    QMenu* m_recent = nullptr;
    QLabel* m_statusUnits;
    QLabel* m_statusSegments;
    QLabel* m_statusCompression;
    QLabel* m_statusCycle;
};

} // namespace sp::ui
