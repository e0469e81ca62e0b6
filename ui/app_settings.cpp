#include "ui/app_settings.h"

#include <QSettings>

namespace sp::ui {

namespace {
QSettings store() { return QSettings(QStringLiteral("SplinePost"), QStringLiteral("splinepost")); }
} // namespace

AppSettings::AppSettings() = default;

QByteArray AppSettings::windowGeometry() const { return store().value(QStringLiteral("window/geometry")).toByteArray(); }
void AppSettings::setWindowGeometry(const QByteArray& g) { store().setValue(QStringLiteral("window/geometry"), g); }
QByteArray AppSettings::windowState() const { return store().value(QStringLiteral("window/state")).toByteArray(); }
void AppSettings::setWindowState(const QByteArray& s) { store().setValue(QStringLiteral("window/state"), s); }
QByteArray AppSettings::splitterState(const QString& name) const
{
    return store().value(QStringLiteral("window/splitter/") + name).toByteArray();
}
void AppSettings::setSplitterState(const QString& name, const QByteArray& s)
{
    store().setValue(QStringLiteral("window/splitter/") + name, s);
}

QString AppSettings::lastFolder() const { return store().value(QStringLiteral("files/lastFolder")).toString(); }
void AppSettings::setLastFolder(const QString& folder) { store().setValue(QStringLiteral("files/lastFolder"), folder); }

QStringList AppSettings::recentFiles() const { return store().value(QStringLiteral("files/recent")).toStringList(); }
void AppSettings::addRecentFile(const QString& path)
{
    QStringList list = recentFiles();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > kMaxRecent)
        list.removeLast();
    store().setValue(QStringLiteral("files/recent"), list);
}

QString AppSettings::machineProfileJson() const { return store().value(QStringLiteral("machine/profile")).toString(); }
void AppSettings::setMachineProfileJson(const QString& json) { store().setValue(QStringLiteral("machine/profile"), json); }

double AppSettings::tolerance() const { return store().value(QStringLiteral("fit/tolerance"), 0.01).toDouble(); }
void AppSettings::setTolerance(double mm) { store().setValue(QStringLiteral("fit/tolerance"), mm); }
QString AppSettings::fitMethod() const
{
    return store().value(QStringLiteral("fit/method"), QStringLiteral("approximate")).toString();
}
void AppSettings::setFitMethod(const QString& method) { store().setValue(QStringLiteral("fit/method"), method); }
bool AppSettings::cornerBlend() const { return store().value(QStringLiteral("fit/cornerBlend"), true).toBool(); }
void AppSettings::setCornerBlend(bool on) { store().setValue(QStringLiteral("fit/cornerBlend"), on); }
bool AppSettings::arcs() const { return store().value(QStringLiteral("fit/arcs"), true).toBool(); }
void AppSettings::setArcs(bool on) { store().setValue(QStringLiteral("fit/arcs"), on); }

QString AppSettings::exportFormat() const
{
    return store().value(QStringLiteral("export/format"), QStringLiteral("fanuc")).toString();
}
void AppSettings::setExportFormat(const QString& format) { store().setValue(QStringLiteral("export/format"), format); }
QString AppSettings::colourMode() const
{
    return store().value(QStringLiteral("view/colourMode"), QStringLiteral("speed")).toString();
}
void AppSettings::setColourMode(const QString& mode) { store().setValue(QStringLiteral("view/colourMode"), mode); }
bool AppSettings::rapidsShown() const { return store().value(QStringLiteral("view/rapids"), true).toBool(); }
void AppSettings::setRapidsShown(bool on) { store().setValue(QStringLiteral("view/rapids"), on); }

int AppSettings::plotSpan() const { return store().value(QStringLiteral("plots/span"), -1).toInt(); }
void AppSettings::setPlotSpan(int span) { store().setValue(QStringLiteral("plots/span"), span); }
bool AppSettings::plotAgainstTime() const { return store().value(QStringLiteral("plots/againstTime"), false).toBool(); }
void AppSettings::setPlotAgainstTime(bool on) { store().setValue(QStringLiteral("plots/againstTime"), on); }

QString AppSettings::language() const { return store().value(QStringLiteral("ui/language")).toString(); }
void AppSettings::setLanguage(const QString& code) { store().setValue(QStringLiteral("ui/language"), code); }

bool AppSettings::firstStart() const { return recentFiles().isEmpty(); }

} // namespace sp::ui
