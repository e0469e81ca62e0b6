<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.splinepost.SplinePost</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>SplinePost</name>
  <summary>Fit CNC G01 programs with quadratic B-splines and plan time-optimal feedrates</summary>
  <description>
    <p>
      SplinePost is a CAM post-processor for CNC milling. It reads the G01 programs CAM systems
      write, or a mesh turned into a finishing toolpath, and fits the points with quadratic
      B-splines within a two-sided tolerance. It then plans the time-optimal feedrate along the
      splines under per-axis acceleration bounds and interpolates at the machine's sampling period.
    </p>
    <p>
      The window shows the original and the fitted toolpath in 3D coloured by planned feed, the
      program text, live compression statistics, and the velocity and acceleration plots. Programs
      are exported as Fanuc G06.2 NURBS, LinuxCNC G5.1, G01, a JSON path or a setpoint stream;
      the same pipeline runs headless for batch export.
    </p>
  </description>
  <launchable type="desktop-id">org.splinepost.SplinePost.desktop</launchable>
  <screenshots>
    <screenshot type="default">
      <caption>The bundled sample: fitted path coloured by planned feed, velocity plot and statistics</caption>
      <image>https://splinepost.org/screenshots/main-window.png</image>
    </screenshot>
  </screenshots>
  <url type="homepage">https://splinepost.org/</url>
  <developer_name>The SplinePost developers</developer_name>
  <content_rating type="oars-1.1"/>
  <provides>
    <binary>splinepost</binary>
  </provides>
  <releases>
    <release version="0.1.0" date="2026-12-12">
      <description>
        <p>First release: fitting, time-optimal planning, interpolation, export, meshes and the desktop window.</p>
      </description>
    </release>
  </releases>
</component>
