<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>sp::ui::ExportDialog</name>
    <message>
        <location filename="../ui/dialogs/export_dialog.cpp" line="+48"/>
        <location line="+32"/>
        <location line="+5"/>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>Fanuc G06.2 NURBS</source>
        <translation type="vanished">Fanuc G06.2 NURBS</translation>
    </message>
    <message>
        <source>LinuxCNC G5.1</source>
        <translation type="vanished">LinuxCNC G5.1</translation>
    </message>
    <message>
        <source>G01 (normalised)</source>
        <translation type="vanished">G01 (normalisiert)</translation>
    </message>
    <message>
        <location line="-30"/>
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
        <source>default (4 in mm, 5 in inch; the program&apos;s own up to 6)</source>
        <translation>Standard (4 bei mm, 5 bei Zoll; die des Programms bis 6)</translation>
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
        <location line="+38"/>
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
        <location filename="../ui/panels/fitting_panel.cpp" line="+36"/>
        <location line="+156"/>
        <source>Fitting</source>
        <translation>Approximation</translation>
    </message>
    <message>
        <location line="-149"/>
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
        <source>Fanuc G06.2 NURBS</source>
        <translation type="vanished">Fanuc G06.2 NURBS</translation>
    </message>
    <message>
        <source>LinuxCNC G5.1</source>
        <translation type="vanished">LinuxCNC G5.1</translation>
    </message>
    <message>
        <source>G01 (normalised)</source>
        <translation type="vanished">G01 (normalisiert)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The G-code the statistics describe: where the fit would cost more blocks than the program&apos;s own lines in this format, the export keeps the lines, and the plan is made of what is written.</source>
        <translation>Der G-Code, den die Statistik beschreibt: Wo die Approximation in diesem Format mehr Sätze kostet als die eigenen Geraden des Programms, behält der Export die Geraden, und geplant wird, was geschrieben wird.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export as</source>
        <translation>Exportieren als</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Fit and plan</source>
        <translation>Approximieren und planen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+135"/>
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
        <location line="-18"/>
        <source>Max deviation</source>
        <translation>Max. Abweichung</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Feature points</source>
        <translation>Merkmalspunkte</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Breaking points</source>
        <translation>Trennpunkte</translation>
    </message>
    <message>
        <location line="-20"/>
        <source>Cycle time</source>
        <translation>Bearbeitungszeit</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Blended corners</source>
        <translation>Verschliffene Ecken</translation>
    </message>
    <message>
        <location line="-20"/>
        <source>Stops</source>
        <translation>Halte</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>What the export gains</source>
        <translation>Was der Export gewinnt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Blocks</source>
        <translation>Sätze</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>vs Douglas–Peucker</source>
        <translation>gegenüber Douglas–Peucker</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Bytes</source>
        <translation>Bytes</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Original, exact stop (G61)</source>
        <translation>Original, Genauhalt (G61)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Original, blended (G64 P)</source>
        <translation>Original, verschliffen (G64 P)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Motion blocks the export writes, and how many times fewer than the program has.</source>
        <translation>Bewegungssätze, die der Export schreibt, und um welchen Faktor weniger als das Programm hat.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many times fewer blocks than a Douglas–Peucker polyline of the same runs within the same tolerance (the usual G1 compressor).</source>
        <translation>Um welchen Faktor weniger Sätze als ein Douglas–Peucker-Polygonzug derselben Läufe in derselben Toleranz (der übliche G1-Kompressor).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Size of the export against the program.</source>
        <translation>Größe des Exports gegenüber dem Programm.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planned cycle time of the export, with the machine profile&apos;s bounds, dwells included.</source>
        <translation>Geplante Bearbeitungszeit des Exports mit den Grenzen des Maschinenprofils, Verweilzeiten eingeschlossen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The program as written, planned by the same planner stopping at every corner (G61): its cycle time and stops, and the export&apos;s time as a fraction of it.</source>
        <translation>Das Programm, wie es geschrieben ist, vom selben Planer mit Halt an jeder Ecke geplant (G61): seine Bearbeitungszeit und Halte, und die Zeit des Exports im Vergleich dazu.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The program as written, planned by the same planner with its corners blended within the corner tolerance (G64 P): its cycle time and stops, and the export&apos;s time as a fraction of it.</source>
        <translation>Das Programm, wie es geschrieben ist, vom selben Planer mit in der Eckentoleranz verschliffenen Ecken geplant (G64 P): seine Bearbeitungszeit und Halte, und die Zeit des Exports im Vergleich dazu.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Places where the planned speed of the export falls to zero.</source>
        <translation>Stellen, an denen die geplante Geschwindigkeit des Exports auf null fällt.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest measured distance between the fitted path and the program&apos;s polyline, both ways.</source>
        <translation>Größter gemessener Abstand zwischen approximierter Bahn und dem Polygonzug des Programms, in beide Richtungen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The fit in detail</source>
        <translation>Die Approximation im Einzelnen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Arcs</source>
        <translation>Bögen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Moving G1 blocks of the program.</source>
        <translation>Bewegte G1-Sätze des Programms.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quadratic B-splines of the fit. Runs joined by blends make one spline however long.</source>
        <translation>Quadratische B-Splines der Approximation. Durch Übergänge verbundene Läufe ergeben einen Spline, wie lang er auch sei.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quadratic spans of all splines, blends included.</source>
        <translation>Quadratische Abschnitte aller Splines, Übergänge eingeschlossen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The paper&apos;s compression ratio: G01 segments per spline. A spline chained through blended corners counts once, so this says little about the export; see Blocks above.</source>
        <translation>Das Kompressionsverhältnis des Artikels: G01-Segmente je Spline. Ein über verschliffene Ecken verketteter Spline zählt einmal, daher sagt es wenig über den Export; siehe Sätze oben.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G01 segments per quadratic span. Below 1 where blends add spans at the corners.</source>
        <translation>G01-Segmente je quadratischem Abschnitt. Unter 1, wo Übergänge an den Ecken Abschnitte hinzufügen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Points the splines pass through (paper §3.2).</source>
        <translation>Punkte, durch die die Splines gehen (Artikel §3.2).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Interior points where a run is split: by distance, by curvature (eq. 2), or to keep the tolerance.</source>
        <translation>Innere Punkte, an denen ein Lauf getrennt wird: nach Abstand, nach Krümmung (Gl. 2) oder um die Toleranz zu halten.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Corners replaced by a tangent blend within the corner tolerance.</source>
        <translation>Ecken, die durch einen tangentialen Übergang in der Eckentoleranz ersetzt sind.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Circular arcs fitted to flat runs.</source>
        <translation>Kreisbögen, an ebene Läufe angepasst.</translation>
    </message>
    <message>
        <location line="-43"/>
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
        <location line="+88"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+2"/>
        <source>%1 of %2 (%3)</source>
        <translation>%1 von %2 (%3)</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>%1 (%2 blocks)</source>
        <translation>%1 (%2 Sätze)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>planning…</source>
        <translation>wird geplant…</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 s (export %2%)</source>
        <translation>%1 s (Export %2 %)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 stops. %2</source>
        <translation>%1 Halte. %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Original, blended (G64 P%1)</source>
        <translation>Original, verschliffen (G64 P%1)</translation>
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
        <location filename="../ui/dialogs/machine_profile_dialog.cpp" line="+60"/>
        <location line="+70"/>
        <location line="+7"/>
        <source>Machine profile</source>
        <translation>Maschinenprofil</translation>
    </message>
    <message>
        <location line="-72"/>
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
        <location line="+2"/>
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
        <location line="+3"/>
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
        <location line="+2"/>
        <source>Sampling period</source>
        <translation>Abtastperiode</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+6"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>Interpolation chord tolerance</source>
        <translation>Sehnentoleranz der Interpolation</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>α (curvature breaks)</source>
        <translation>α (Krümmungstrennung)</translation>
    </message>
    <message>
        <location line="+3"/>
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
        <location filename="../ui/main_window.cpp" line="+53"/>
        <location line="+468"/>
        <source>SplinePost</source>
        <translation>SplinePost</translation>
    </message>
    <message>
        <location line="-426"/>
        <source>Fitting and planning</source>
        <translation>Approximation und Planung</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location line="+23"/>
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
        <location line="+295"/>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <location line="-288"/>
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
        <location line="+2"/>
        <source>&amp;Tool table…</source>
        <translation>&amp;Werkzeugtabelle…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Keep cutter compensation for the controller</source>
        <translation>Fräserradiuskorrektur der Steuerung &amp;überlassen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>G41/G42 moves read as programmed and written as read, never fitted</source>
        <translation>G41/G42-Bewegungen wie programmiert gelesen und wie gelesen geschrieben, nie angenähert</translation>
    </message>
    <message>
        <location line="+6"/>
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
        <location line="+40"/>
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
        <source>Stops</source>
        <translation>Halte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Breaking and feature points</source>
        <translation>Trenn- und Merkmalspunkte</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>&amp;Colour the fitted path by</source>
        <translation>Approximierte Bahn &amp;färben nach</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Planned speed</source>
        <translation>Geplante Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Element type</source>
        <translation>Elementart</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Deviation from the program</source>
        <translation>Abweichung vom Programm</translation>
    </message>
    <message>
        <location line="+26"/>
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
        <location line="+246"/>
        <source>%1 export: %2 blocks (%3× fewer)</source>
        <translation>%1-Export: %2 Sätze (%3× weniger)</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Open tool table</source>
        <translation>Werkzeugtabelle öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tool tables (*.tbl);;All files (*)</source>
        <translation>Werkzeugtabellen (*.tbl);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+7"/>
        <source>Tool table</source>
        <translation>Werkzeugtabelle</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Units of its diameters:</source>
        <translation>Einheit der Durchmesser:</translation>
    </message>
    <message>
        <location line="-382"/>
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
        <location line="+88"/>
        <source>&amp;Go</source>
        <translation>&amp;Gehe zu</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Next stop</source>
        <translation>&amp;Nächster Halt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Previous stop</source>
        <translation>&amp;Vorheriger Halt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Next cutting &amp;run</source>
        <translation>Nächster Schnitt&amp;lauf</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Previous cutting r&amp;un</source>
        <translation>Vorheriger Schnittla&amp;uf</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The &amp;slowest place</source>
        <translation>Die lang&amp;samste Stelle</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>There is no such place.</source>
        <translation>Eine solche Stelle gibt es nicht.</translation>
    </message>
    <message>
        <location line="+126"/>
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
        <location line="+74"/>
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
        <location line="+6"/>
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
    <name>sp::ui::OverviewStrip</name>
    <message>
        <location filename="../ui/charts/overview_strip.cpp" line="+21"/>
        <source>The planned speed of the whole program; the band is what the plots show. Click to go there.</source>
        <translation>Die geplante Geschwindigkeit des ganzen Programms; das Band ist, was die Diagramme zeigen. Klicken, um dorthin zu gehen.</translation>
    </message>
</context>
<context>
    <name>sp::ui::PlotsPanel</name>
    <message>
        <location filename="../ui/charts/plots_panel.cpp" line="+122"/>
        <source>2 s around the selection</source>
        <translation>2 s um die Auswahl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>5 s around the selection</source>
        <translation>5 s um die Auswahl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>20 s around the selection</source>
        <translation>20 s um die Auswahl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>60 s around the selection</source>
        <translation>60 s um die Auswahl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The selected cutting run</source>
        <translation>Der gewählte Schnittlauf</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The whole program</source>
        <translation>Das ganze Programm</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How much of the program the plots show around the selected place (select a line, a move in 3D or a place in a plot).</source>
        <translation>Wie viel des Programms die Diagramme um die gewählte Stelle zeigen (eine Zeile, eine Bewegung in 3D oder eine Stelle in einem Diagramm wählen).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>against arc length</source>
        <translation>über der Bogenlänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>against time</source>
        <translation>über der Zeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>What the velocity plot&apos;s horizontal axis is: the distance along the path, or the time of the motion.</source>
        <translation>Was die waagerechte Achse des Geschwindigkeitsdiagramms ist: der Weg entlang der Bahn oder die Zeit der Bewegung.</translation>
    </message>
    <message>
        <location line="+42"/>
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
        <location line="+1"/>
        <source>The program as written (G64 P)</source>
        <translation>Das Programm wie geschrieben (G64 P)</translation>
    </message>
    <message>
        <location line="-27"/>
        <location line="+34"/>
        <source>arc length [mm]</source>
        <translation>Bogenlänge [mm]</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+98"/>
        <source>speed [%1]</source>
        <translation>Geschwindigkeit [%1]</translation>
    </message>
    <message>
        <location line="-91"/>
        <source>Selected place</source>
        <translation>Gewählte Stelle</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Velocity</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+6"/>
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
        <location line="-65"/>
        <location line="+72"/>
        <source>time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>acceleration [mm/s²]</source>
        <translation>Beschleunigung [mm/s²]</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Accelerations</source>
        <translation>Beschleunigungen</translation>
    </message>
</context>
<context>
    <name>sp::ui::ToolpathView</name>
    <message>
        <location filename="../ui/views/toolpath_view.cpp" line="+554"/>
        <source>%1 mm/min</source>
        <translation>%1 mm/min</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>planned feed</source>
        <translation>geplanter Vorschub</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>deviation</source>
        <translation>Abweichung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>fitted as</source>
        <translation>approximiert als</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>spline</source>
        <translation>Spline</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>arc</source>
        <translation>Bogen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>line</source>
        <translation>Gerade</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>blend</source>
        <translation>Übergang</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>as written</source>
        <translation>wie geschrieben</translation>
    </message>
</context>
</TS>
