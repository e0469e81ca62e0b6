<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>sp::ui::ExportDialog</name>
    <message>
        <location filename="../ui/dialogs/export_dialog.cpp" line="+39"/>
        <location line="+33"/>
        <location line="+5"/>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <location line="-33"/>
        <source>Fanuc G06.2 NURBS</source>
        <translation>Fanuc G06.2 NURBS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LinuxCNC G5.1</source>
        <translation>LinuxCNC G5.1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G01 (normalised)</source>
        <translation>G01 (normalisiert)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path JSON with the plan</source>
        <translation>Bahn-JSON mit der Planung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Setpoint stream (CSV)</source>
        <translation>Sollwertstrom (CSV)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>default (4 in mm, 5 in inch)</source>
        <translation>Standard (4 bei mm, 5 bei Zoll)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decimals</source>
        <translation>Nachkommastellen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Export…</source>
        <translation>Exportieren…</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>Computing what the export writes…</source>
        <translation>Berechne, was der Export schreibt…</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>%1 motion blocks (input %2): block ratio %3</source>
        <translation>%1 Bewegungssätze (Eingabe %2): Satzverhältnis %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 splines move in Z and keep their G1 blocks (G5.1 is XY only)</source>
        <translation>%1 Splines bewegen sich in Z und behalten ihre G1-Sätze (G5.1 kennt nur XY)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 splines of the program are written as G1 blocks (the format has no curve for them)</source>
        <translation>%1 Splines des Programms werden als G1-Sätze geschrieben (das Format kennt für sie keine Kurve)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 bytes (input %2)</source>
        <translation>%1 Bytes (Eingabe %2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>cycle time %1 s</source>
        <translation>Bearbeitungszeit %1 s</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>nothing to export</source>
        <translation>nichts zu exportieren</translation>
    </message>
</context>
<context>
    <name>sp::ui::FittingPanel</name>
    <message>
        <location filename="../ui/panels/fitting_panel.cpp" line="+28"/>
        <location line="+135"/>
        <source>Fitting</source>
        <translation>Approximation</translation>
    </message>
    <message>
        <location line="-128"/>
        <location line="+14"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>Two-sided fitting tolerance: the fitted path stays this close to the program&apos;s polyline, and the polyline to it.</source>
        <translation>Zweiseitige Toleranz: Die approximierte Bahn bleibt so nah am Polygonzug des Programms und der Polygonzug an ihr.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tolerance</source>
        <translation>Toleranz</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Curvature breaking coefficient α of eq. (2): κ &gt; α·amax/F² breaks the path.</source>
        <translation>Krümmungs-Trennkoeffizient α aus Gl. (2): κ &gt; α·amax/F² trennt die Bahn.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>α (curvature breaks)</source>
        <translation>α (Krümmungstrennung)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>G01 segments longer than this stay lines.</source>
        <translation>Längere G01-Segmente bleiben Geraden.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Break length</source>
        <translation>Trennlänge</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Least-squares span chain</source>
        <translation>Kette nach kleinsten Quadraten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paper (feature points, interpolation)</source>
        <translation>Wie im Artikel (Merkmalspunkte, Interpolation)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Method</source>
        <translation>Verfahren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blend corners</source>
        <translation>Ecken verschleifen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Replace corners by blends within the tolerance, so the tool slows down there instead of stopping. Off: stop at every corner, as the paper does (shorter programs).</source>
        <translation>Ecken innerhalb der Toleranz durch Übergänge ersetzen, damit das Werkzeug dort nur verlangsamt statt anzuhalten. Aus: an jeder Ecke anhalten wie im Artikel (kürzere Programme).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Arcs for flat contours</source>
        <translation>Bögen für ebene Konturen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Fit runs at constant Z by arcs and lines too (G2/G3), where they need fewer blocks than splines and their stops cost little time.</source>
        <translation>Läufe in konstanter Z-Höhe auch mit Bögen und Geraden annähern (G2/G3), wo sie weniger Sätze als Splines brauchen und ihre Halte wenig Zeit kosten.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Fit and plan</source>
        <translation>Approximieren und planen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Statistics</source>
        <translation>Statistik</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>G01 segments</source>
        <translation>G01-Segmente</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Splines</source>
        <translation>Splines</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pieces</source>
        <translation>Abschnitte</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Compression (G01/splines)</source>
        <translation>Kompression (G01/Splines)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Compression (G01/pieces)</source>
        <translation>Kompression (G01/Abschnitte)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max deviation</source>
        <translation>Max. Abweichung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Feature points</source>
        <translation>Merkmalspunkte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Breaking points</source>
        <translation>Trennpunkte</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cycle time</source>
        <translation>Bearbeitungszeit</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Blended corners</source>
        <translation>Verschliffene Ecken</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Stops</source>
        <translation>Halte</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Arcs</source>
        <translation>Bögen</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>Reading</source>
        <translation>Lesen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Drop-cutter toolpath</source>
        <translation>Werkzeugbahn (Drop-Cutter)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planning</source>
        <translation>Planung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sampling for the views</source>
        <translation>Abtastung für die Ansichten</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
</context>
<context>
    <name>sp::ui::InputErrorsDialog</name>
    <message>
        <location filename="../ui/dialogs/input_errors_dialog.cpp" line="+14"/>
        <source>Input errors</source>
        <translation>Eingabefehler</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 could not be read:</source>
        <translation>%1 konnte nicht gelesen werden:</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>line %1, column %2: %3</source>
        <translation>Zeile %1, Spalte %2: %3</translation>
    </message>
</context>
<context>
    <name>sp::ui::MachineProfileDialog</name>
    <message>
        <location filename="../ui/dialogs/machine_profile_dialog.cpp" line="+58"/>
        <location line="+64"/>
        <location line="+7"/>
        <source>Machine profile</source>
        <translation>Maschinenprofil</translation>
    </message>
    <message>
        <location line="-66"/>
        <source>(choose a preset)</source>
        <translation>(Vorlage wählen)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Preset</source>
        <translation>Vorlage</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> mm/s²</source>
        <translation> mm/s²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Acceleration %1</source>
        <translation>Beschleunigung %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Velocity %1</source>
        <translation>Geschwindigkeit %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source> mm/min</source>
        <translation> mm/min</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Maximum feed</source>
        <translation>Maximaler Vorschub</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rapid feed</source>
        <translation>Eilgang</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sampling period</source>
        <translation>Abtastperiode</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+4"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Interpolation chord tolerance</source>
        <translation>Sehnentoleranz der Interpolation</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>α (curvature breaks)</source>
        <translation>α (Krümmungstrennung)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Break length</source>
        <translation>Trennlänge</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Load…</source>
        <translation>Laden…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save…</source>
        <translation>Speichern…</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Load machine profile</source>
        <translation>Maschinenprofil laden</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+7"/>
        <source>Machine profiles (*.json)</source>
        <translation>Maschinenprofile (*.json)</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Save machine profile</source>
        <translation>Maschinenprofil speichern</translation>
    </message>
</context>
<context>
    <name>sp::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="+47"/>
        <location line="+274"/>
        <source>SplinePost</source>
        <translation>SplinePost</translation>
    </message>
    <message>
        <location line="-247"/>
        <source>Fitting and planning</source>
        <translation>Approximation und Planung</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Main</source>
        <translation>Haupt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Programs and meshes (*.ngc *.nc *.gcode *.tap *.cnc *.txt *.stl *.obj *.ply *.off);;All files (*)</source>
        <translation>Programme und Netze (*.ngc *.nc *.gcode *.tap *.cnc *.txt *.stl *.obj *.ply *.off);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+128"/>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <location line="-121"/>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open the &amp;sample</source>
        <translation>&amp;Beispiel öffnen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Export…</source>
        <translation>&amp;Exportieren…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Machine profile…</source>
        <translation>&amp;Maschinenprofil…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ctrl+M</source>
        <translation>Ctrl+M</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Run</source>
        <translation>&amp;Ausführen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Fit and plan</source>
        <translation>&amp;Approximieren und planen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Cancel</source>
        <translation>Ab&amp;brechen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Original G01 path</source>
        <translation>Ursprüngliche G01-Bahn</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fitted path</source>
        <translation>Approximierte Bahn</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rapids</source>
        <translation>Eilgänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Breaking and feature points</source>
        <translation>Trenn- und Merkmalspunkte</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Top</source>
        <translation>Oben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Front</source>
        <translation>Vorne</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Side</source>
        <translation>Seite</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Isometric</source>
        <translation>Isometrisch</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Fit to view</source>
        <translation>Einpassen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>System</source>
        <translation>System</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The language changes when SplinePost is started again.</source>
        <translation>Die Sprache wechselt beim nächsten Start von SplinePost.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About SplinePost</source>
        <translation>Ü&amp;ber SplinePost</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About SplinePost</source>
        <translation>Über SplinePost</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;SplinePost %1&lt;/b&gt;&lt;p&gt;Quadratic B-spline fitting and time-optimal feedrate planning for CNC milling programs, after Zhang, Yan, Yuan, Wang and Gao, Sci China Inf Sci 2011.&lt;/p&gt;</source>
        <translation>&lt;b&gt;SplinePost %1&lt;/b&gt;&lt;p&gt;Approximation mit quadratischen B-Splines und zeitoptimale Vorschubplanung für CNC-Fräsprogramme, nach Zhang, Yan, Yuan, Wang und Gao, Sci China Inf Sci 2011.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>%1 does not exist.</source>
        <translation>%1 existiert nicht.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 – SplinePost</source>
        <translation>%1 – SplinePost</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>(making the toolpath from the mesh…)</source>
        <translation>(Werkzeugbahn wird aus dem Netz erzeugt…)</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>no program</source>
        <translation>kein Programm</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>program in inch (shown in mm)</source>
        <translation>Programm in Zoll (in mm angezeigt)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 G01 segments</source>
        <translation>%1 G01-Segmente</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>compression %1</source>
        <translation>Kompression %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>cycle time %1 s</source>
        <translation>Bearbeitungszeit %1 s</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open a program first.</source>
        <translation>Bitte zuerst ein Programm öffnen.</translation>
    </message>
</context>
<context>
    <name>sp::ui::PlotsPanel</name>
    <message>
        <location filename="../ui/charts/plots_panel.cpp" line="+72"/>
        <source>Velocity along the path</source>
        <translation>Geschwindigkeit entlang der Bahn</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>VLC (axis accelerations)</source>
        <translation>Grenzkurve VLC (Achsbeschleunigungen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed limit (VLC, feed, chord error)</source>
        <translation>Geschwindigkeitsgrenze (VLC, Vorschub, Sehnenfehler)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planned speed</source>
        <translation>Geplante Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>At the interpolation points</source>
        <translation>An den Interpolationspunkten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>arc length [mm]</source>
        <translation>Bogenlänge [mm]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>speed [mm/s]</source>
        <translation>Geschwindigkeit [mm/s]</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Velocity</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Axis accelerations at the interpolation points</source>
        <translation>Achsbeschleunigungen an den Interpolationspunkten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a%1</source>
        <translation>a%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>±A%1</source>
        <translation>±A%1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>acceleration [mm/s²]</source>
        <translation>Beschleunigung [mm/s²]</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Accelerations</source>
        <translation>Beschleunigungen</translation>
    </message>
</context>
<context>
    <name>sp::ui::ToolpathView</name>
    <message>
        <location filename="../ui/views/toolpath_view.cpp" line="+97"/>
        <source>%1 mm/min</source>
        <translation>%1 mm/min</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>planned feed</source>
        <translation>geplanter Vorschub</translation>
    </message>
</context>
</TS>
