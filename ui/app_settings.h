#pragma once
/// @file The one place the application reads and writes QSettings.

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace sp::ui {

class AppSettings {
public:
    AppSettings();

    QByteArray windowGeometry() const;
    void setWindowGeometry(const QByteArray& g);
    QByteArray windowState() const;
    void setWindowState(const QByteArray& s);
    /// The sizes of the window's splitter `name` (QSplitter::saveState), so the panels keep
    /// their widths across a restart.
    QByteArray splitterState(const QString& name) const;
    void setSplitterState(const QString& name, const QByteArray& s);

    QString lastFolder() const;
    void setLastFolder(const QString& folder);

    QStringList recentFiles() const;
    void addRecentFile(const QString& path); ///< most recent first, at most kMaxRecent
    static constexpr int kMaxRecent = 8;

    /// Machine profile JSON as last used (empty: the built-in default).
    QString machineProfileJson() const;
    void setMachineProfileJson(const QString& json);

    double tolerance() const; ///< [mm]
    void setTolerance(double mm);
    /// The fitting choices of the fitting panel: "approximate" or "paper", blends, arcs.
    QString fitMethod() const;
    void setFitMethod(const QString& method);
    bool cornerBlend() const;
    void setCornerBlend(bool on);
    bool arcs() const;
    void setArcs(bool on);

    /// The G-code format the window's statistics describe: "fanuc", "linuxcnc" or "g01".
    QString exportFormat() const;
    void setExportFormat(const QString& format);
    /// How the 3D view colours the fitted path: "speed", "element" or "deviation".
    QString colourMode() const;
    void setColourMode(const QString& mode);
    bool rapidsShown() const;
    void setRapidsShown(bool on);
    /// The plots' span (PlotsPanel::Span as a number, −1: none kept) and axis.
    int plotSpan() const;
    void setPlotSpan(int span);
    bool plotAgainstTime() const;
    void setPlotAgainstTime(bool on);

    /// UI language: "" follows the system locale, else "en", "de", "zh_CN".
    QString language() const;
    void setLanguage(const QString& code);

    bool firstStart() const; ///< no file was ever opened
};

} // namespace sp::ui
