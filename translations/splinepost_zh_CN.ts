<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>sp::ui::ExportDialog</name>
    <message>
        <location filename="../ui/dialogs/export_dialog.cpp" line="+48"/>
        <location line="+32"/>
        <location line="+5"/>
        <source>Export</source>
        <translation>导出</translation>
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
        <translation type="vanished">G01（规范化）</translation>
    </message>
    <message>
        <location line="-30"/>
        <source>Path JSON with the plan</source>
        <translation>含规划的路径 JSON</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Setpoint stream (CSV)</source>
        <translation>插补点序列（CSV）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Format</source>
        <translation>格式</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>default (4 in mm, 5 in inch; the program&apos;s own up to 6)</source>
        <translation>默认（毫米 4 位，英寸 5 位；程序自身的位数最多 6 位）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decimals</source>
        <translation>小数位数</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Export…</source>
        <translation>导出…</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>Computing what the export writes…</source>
        <translation>正在计算导出内容…</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>%1 motion blocks (input %2): block ratio %3</source>
        <translation>%1 个运动程序段（输入 %2）：程序段比 %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 splines move in Z and keep their G1 blocks (G5.1 is XY only)</source>
        <translation>%1 条样条在 Z 向运动，保留其 G1 程序段（G5.1 仅支持 XY）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 splines of the program are written as G1 blocks (the format has no curve for them)</source>
        <translation>程序中的 %1 条样条以 G1 程序段写出（该格式没有对应的曲线）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 bytes (input %2)</source>
        <translation>%1 字节（输入 %2）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>cycle time %1 s</source>
        <translation>加工时间 %1 秒</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>nothing to export</source>
        <translation>没有可导出的内容</translation>
    </message>
</context>
<context>
    <name>sp::ui::FittingPanel</name>
    <message>
        <location filename="../ui/panels/fitting_panel.cpp" line="+36"/>
        <location line="+156"/>
        <source>Fitting</source>
        <translation>拟合</translation>
    </message>
    <message>
        <location line="-149"/>
        <location line="+14"/>
        <source> mm</source>
        <translation> 毫米</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>Two-sided fitting tolerance: the fitted path stays this close to the program&apos;s polyline, and the polyline to it.</source>
        <translation>双向拟合公差：拟合路径与程序折线之间的距离在两个方向上都不超过此值。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tolerance</source>
        <translation>公差</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Curvature breaking coefficient α of eq. (2): κ &gt; α·amax/F² breaks the path.</source>
        <translation>式 (2) 的曲率分割系数 α：κ &gt; α·amax/F² 处分割路径。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>α (curvature breaks)</source>
        <translation>α（曲率分割）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>G01 segments longer than this stay lines.</source>
        <translation>长于此值的 G01 线段保持为直线。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Break length</source>
        <translation>分割长度</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Least-squares span chain</source>
        <translation>最小二乘曲线段链</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paper (feature points, interpolation)</source>
        <translation>论文方法（特征点，插值）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blend corners</source>
        <translation>拐角过渡</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Replace corners by blends within the tolerance, so the tool slows down there instead of stopping. Off: stop at every corner, as the paper does (shorter programs).</source>
        <translation>在公差范围内用过渡曲线替换拐角，使刀具在拐角处减速而不停止。关闭：与论文一样在每个拐角停止（程序更短）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Arcs for flat contours</source>
        <translation>平面轮廓使用圆弧</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Fit runs at constant Z by arcs and lines too (G2/G3), where they need fewer blocks than splines and their stops cost little time.</source>
        <translation>对 Z 恒定的路径段也用圆弧和直线拟合（G2/G3），在其程序段少于样条且停顿耗时很少时采用。</translation>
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
        <translation type="vanished">G01（规范化）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The G-code the statistics describe: where the fit would cost more blocks than the program&apos;s own lines in this format, the export keeps the lines, and the plan is made of what is written.</source>
        <translation>统计所描述的 G 代码：在此格式下拟合比程序自身的直线需要更多程序段时，导出保留直线，规划针对实际写出的内容。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export as</source>
        <translation>导出格式</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Fit and plan</source>
        <translation>拟合并规划</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+135"/>
        <source>G01 segments</source>
        <translation>G01 线段</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Splines</source>
        <translation>样条</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pieces</source>
        <translation>曲线段</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Compression (G01/splines)</source>
        <translation>压缩比（G01/样条）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Compression (G01/pieces)</source>
        <translation>压缩比（G01/曲线段）</translation>
    </message>
    <message>
        <location line="-18"/>
        <source>Max deviation</source>
        <translation>最大偏差</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Feature points</source>
        <translation>特征点</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Breaking points</source>
        <translation>分割点</translation>
    </message>
    <message>
        <location line="-20"/>
        <source>Cycle time</source>
        <translation>加工时间</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Blended corners</source>
        <translation>过渡拐角</translation>
    </message>
    <message>
        <location line="-20"/>
        <source>Stops</source>
        <translation>停止次数</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>What the export gains</source>
        <translation>导出的收益</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Blocks</source>
        <translation>程序段</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>vs Douglas–Peucker</source>
        <translation>相对 Douglas–Peucker</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Bytes</source>
        <translation>字节</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Original, exact stop (G61)</source>
        <translation>原程序，准停 (G61)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Original, blended (G64 P)</source>
        <translation>原程序，过渡 (G64 P)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Motion blocks the export writes, and how many times fewer than the program has.</source>
        <translation>导出写出的运动程序段数，以及比原程序少多少倍。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many times fewer blocks than a Douglas–Peucker polyline of the same runs within the same tolerance (the usual G1 compressor).</source>
        <translation>比相同公差下同一段路径的 Douglas–Peucker 折线（常用的 G1 压缩方法）少多少倍程序段。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Size of the export against the program.</source>
        <translation>导出文件相对原程序的大小。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planned cycle time of the export, with the machine profile&apos;s bounds, dwells included.</source>
        <translation>按机床配置的限制规划的导出加工时间，含暂停。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The program as written, planned by the same planner stopping at every corner (G61): its cycle time and stops, and the export&apos;s time as a fraction of it.</source>
        <translation>原样的程序，由同一规划器在每个拐角停止（G61）规划：其加工时间和停止次数，以及导出时间与之相比的比例。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The program as written, planned by the same planner with its corners blended within the corner tolerance (G64 P): its cycle time and stops, and the export&apos;s time as a fraction of it.</source>
        <translation>原样的程序，由同一规划器在拐角公差内过渡（G64 P）规划：其加工时间和停止次数，以及导出时间与之相比的比例。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Places where the planned speed of the export falls to zero.</source>
        <translation>导出的规划速度降为零的位置。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest measured distance between the fitted path and the program&apos;s polyline, both ways.</source>
        <translation>拟合路径与程序折线之间双向测得的最大距离。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The fit in detail</source>
        <translation>拟合详情</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Arcs</source>
        <translation>圆弧</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Moving G1 blocks of the program.</source>
        <translation>程序中有运动的 G1 程序段。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quadratic B-splines of the fit. Runs joined by blends make one spline however long.</source>
        <translation>拟合得到的二次 B 样条。由过渡连接的路径无论多长都算一条样条。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quadratic spans of all splines, blends included.</source>
        <translation>所有样条的二次段，含过渡段。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The paper&apos;s compression ratio: G01 segments per spline. A spline chained through blended corners counts once, so this says little about the export; see Blocks above.</source>
        <translation>论文中的压缩比：每条样条对应的 G01 段数。经过渡拐角连成的一条样条只计一次，因此它对导出说明不多；请看上方的程序段。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G01 segments per quadratic span. Below 1 where blends add spans at the corners.</source>
        <translation>每个二次段对应的 G01 段数。拐角处的过渡会增加段数，因此可能小于 1。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Points the splines pass through (paper §3.2).</source>
        <translation>样条经过的点（论文 §3.2）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Interior points where a run is split: by distance, by curvature (eq. 2), or to keep the tolerance.</source>
        <translation>路径被分割的内部点：按距离、按曲率（式 2）或为保证公差。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Corners replaced by a tangent blend within the corner tolerance.</source>
        <translation>在拐角公差内被相切过渡替代的拐角。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Circular arcs fitted to flat runs.</source>
        <translation>拟合到平面路径的圆弧。</translation>
    </message>
    <message>
        <location line="-43"/>
        <source>Reading</source>
        <translation>读取</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Drop-cutter toolpath</source>
        <translation>落刀法刀具路径</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planning</source>
        <translation>规划</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sampling for the views</source>
        <translation>为视图采样</translation>
    </message>
    <message>
        <location line="+88"/>
        <source>%1 mm</source>
        <translation>%1 毫米</translation>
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
        <translation>%1 / %2（%3）</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>%1 (%2 blocks)</source>
        <translation>%1（%2 个程序段）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>planning…</source>
        <translation>规划中…</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 s (export %2%)</source>
        <translation>%1 秒（导出 %2%）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 stops. %2</source>
        <translation>%1 次停止。%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Original, blended (G64 P%1)</source>
        <translation>原程序，过渡 (G64 P%1)</translation>
    </message>
</context>
<context>
    <name>sp::ui::InputErrorsDialog</name>
    <message>
        <location filename="../ui/dialogs/input_errors_dialog.cpp" line="+14"/>
        <source>Input errors</source>
        <translation>输入错误</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 could not be read:</source>
        <translation>无法读取 %1：</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>line %1, column %2: %3</source>
        <translation>第 %1 行，第 %2 列：%3</translation>
    </message>
</context>
<context>
    <name>sp::ui::MachineProfileDialog</name>
    <message>
        <location filename="../ui/dialogs/machine_profile_dialog.cpp" line="+60"/>
        <location line="+70"/>
        <location line="+7"/>
        <source>Machine profile</source>
        <translation>机床参数</translation>
    </message>
    <message>
        <location line="-72"/>
        <source>(choose a preset)</source>
        <translation>（选择预设）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Preset</source>
        <translation>预设</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> mm/s²</source>
        <translation> 毫米/秒²</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Acceleration %1</source>
        <translation>%1 轴加速度</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> mm/s</source>
        <translation> 毫米/秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Velocity %1</source>
        <translation>%1 轴速度</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+3"/>
        <source> mm/min</source>
        <translation> 毫米/分</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Maximum feed</source>
        <translation>最大进给</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rapid feed</source>
        <translation>快速移动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> ms</source>
        <translation> 毫秒</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sampling period</source>
        <translation>插补周期</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+6"/>
        <source> mm</source>
        <translation> 毫米</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>Interpolation chord tolerance</source>
        <translation>插补弦高误差</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>α (curvature breaks)</source>
        <translation>α（曲率分割）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Break length</source>
        <translation>分割长度</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Load…</source>
        <translation>载入…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save…</source>
        <translation>保存…</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Load machine profile</source>
        <translation>载入机床参数</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+7"/>
        <source>Machine profiles (*.json)</source>
        <translation>机床参数文件 (*.json)</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Save machine profile</source>
        <translation>保存机床参数</translation>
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
        <translation>拟合与规划</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Programs and meshes (*.ngc *.nc *.gcode *.tap *.cnc *.txt *.stl *.obj *.ply *.off);;All files (*)</source>
        <translation>程序和网格 (*.ngc *.nc *.gcode *.tap *.cnc *.txt *.stl *.obj *.ply *.off);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+295"/>
        <source>Open</source>
        <translation>打开</translation>
    </message>
    <message>
        <location line="-288"/>
        <source>Open &amp;recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open the &amp;sample</source>
        <translation>打开示例(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Export…</source>
        <translation>导出(&amp;E)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Machine profile…</source>
        <translation>机床参数(&amp;M)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ctrl+M</source>
        <translation>Ctrl+M</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Tool table…</source>
        <translation>刀具表(&amp;T)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Keep cutter compensation for the controller</source>
        <translation>刀具半径补偿交由控制器(&amp;K)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>G41/G42 moves read as programmed and written as read, never fitted</source>
        <translation>G41/G42 运动按编程读取、按读取写出，不拟合</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Fit and plan</source>
        <translation>拟合并规划(&amp;F)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Cancel</source>
        <translation>取消(&amp;C)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Original G01 path</source>
        <translation>原始 G01 路径</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fitted path</source>
        <translation>拟合路径</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rapids</source>
        <translation>快速移动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stops</source>
        <translation>停止</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Breaking and feature points</source>
        <translation>分割点和特征点</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>&amp;Colour the fitted path by</source>
        <translation>拟合路径着色依据(&amp;C)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Planned speed</source>
        <translation>规划速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Element type</source>
        <translation>元素类型</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Deviation from the program</source>
        <translation>与程序的偏差</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Top</source>
        <translation>俯视</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Front</source>
        <translation>前视</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Side</source>
        <translation>侧视</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Isometric</source>
        <translation>等轴测</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Fit to view</source>
        <translation>适合窗口</translation>
    </message>
    <message>
        <location line="+246"/>
        <source>%1 export: %2 blocks (%3× fewer)</source>
        <translation>%1 导出：%2 个程序段（少 %3 倍）</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Open tool table</source>
        <translation>打开刀具表</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tool tables (*.tbl);;All files (*)</source>
        <translation>刀具表 (*.tbl);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+7"/>
        <source>Tool table</source>
        <translation>刀具表</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Units of its diameters:</source>
        <translation>直径的单位：</translation>
    </message>
    <message>
        <location line="-382"/>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>System</source>
        <translation>跟随系统</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The language changes when SplinePost is started again.</source>
        <translation>重新启动 SplinePost 后语言生效。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About SplinePost</source>
        <translation>关于 SplinePost(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About SplinePost</source>
        <translation>关于 SplinePost</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;SplinePost %1&lt;/b&gt;&lt;p&gt;Quadratic B-spline fitting and time-optimal feedrate planning for CNC milling programs, after Zhang, Yan, Yuan, Wang and Gao, Sci China Inf Sci 2011.&lt;/p&gt;</source>
        <translation>&lt;b&gt;SplinePost %1&lt;/b&gt;&lt;p&gt;数控铣削程序的二次 B 样条拟合与时间最优进给速度规划，方法依据 Zhang、Yan、Yuan、Wang、Gao，Sci China Inf Sci 2011。&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+88"/>
        <source>&amp;Go</source>
        <translation>转到(&amp;G)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Next stop</source>
        <translation>下一个停止点(&amp;N)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Previous stop</source>
        <translation>上一个停止点(&amp;P)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Next cutting &amp;run</source>
        <translation>下一段切削(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Previous cutting r&amp;un</source>
        <translation>上一段切削(&amp;U)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The &amp;slowest place</source>
        <translation>最慢处(&amp;S)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>There is no such place.</source>
        <translation>没有这样的位置。</translation>
    </message>
    <message>
        <location line="+126"/>
        <source>%1 does not exist.</source>
        <translation>%1 不存在。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 – SplinePost</source>
        <translation>%1 – SplinePost</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>(making the toolpath from the mesh…)</source>
        <translation>（正在由网格生成刀具路径…）</translation>
    </message>
    <message>
        <location line="+74"/>
        <source>no program</source>
        <translation>无程序</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>program in inch (shown in mm)</source>
        <translation>英寸程序（以毫米显示）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mm</source>
        <translation>毫米</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 G01 segments</source>
        <translation>%1 条 G01 线段</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>cycle time %1 s</source>
        <translation>加工时间 %1 秒</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open a program first.</source>
        <translation>请先打开一个程序。</translation>
    </message>
</context>
<context>
    <name>sp::ui::OverviewStrip</name>
    <message>
        <location filename="../ui/charts/overview_strip.cpp" line="+21"/>
        <source>The planned speed of the whole program; the band is what the plots show. Click to go there.</source>
        <translation>整个程序的规划速度；色带为图表显示的范围。单击可跳转到该处。</translation>
    </message>
</context>
<context>
    <name>sp::ui::PlotsPanel</name>
    <message>
        <location filename="../ui/charts/plots_panel.cpp" line="+122"/>
        <source>2 s around the selection</source>
        <translation>所选位置前后 2 秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>5 s around the selection</source>
        <translation>所选位置前后 5 秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>20 s around the selection</source>
        <translation>所选位置前后 20 秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>60 s around the selection</source>
        <translation>所选位置前后 60 秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The selected cutting run</source>
        <translation>所选的切削段</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The whole program</source>
        <translation>整个程序</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How much of the program the plots show around the selected place (select a line, a move in 3D or a place in a plot).</source>
        <translation>图表在所选位置周围显示多少程序内容（选择一行、三维中的一段运动或图表中的一个位置）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>against arc length</source>
        <translation>按弧长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>against time</source>
        <translation>按时间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>What the velocity plot&apos;s horizontal axis is: the distance along the path, or the time of the motion.</source>
        <translation>速度图横轴的含义：沿路径的距离，或运动的时间。</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Velocity along the path</source>
        <translation>沿路径的速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>VLC (axis accelerations)</source>
        <translation>速度极限曲线 VLC（轴加速度）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed limit (VLC, feed, chord error)</source>
        <translation>速度上限（VLC、进给、弦高误差）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planned speed</source>
        <translation>规划速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>At the interpolation points</source>
        <translation>插补点处</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The program as written (G64 P)</source>
        <translation>原样的程序 (G64 P)</translation>
    </message>
    <message>
        <location line="-27"/>
        <location line="+34"/>
        <source>arc length [mm]</source>
        <translation>弧长 [毫米]</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+98"/>
        <source>speed [%1]</source>
        <translation>速度 [%1]</translation>
    </message>
    <message>
        <location line="-91"/>
        <source>Selected place</source>
        <translation>所选位置</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Velocity</source>
        <translation>速度</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Axis accelerations at the interpolation points</source>
        <translation>插补点处的各轴加速度</translation>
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
        <translation>时间 [秒]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>acceleration [mm/s²]</source>
        <translation>加速度 [毫米/秒²]</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Accelerations</source>
        <translation>加速度</translation>
    </message>
</context>
<context>
    <name>sp::ui::ToolpathView</name>
    <message>
        <location filename="../ui/views/toolpath_view.cpp" line="+554"/>
        <source>%1 mm/min</source>
        <translation>%1 毫米/分</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>planned feed</source>
        <translation>规划进给</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>deviation</source>
        <translation>偏差</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>fitted as</source>
        <translation>拟合为</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>spline</source>
        <translation>样条</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>arc</source>
        <translation>圆弧</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>line</source>
        <translation>直线</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>blend</source>
        <translation>过渡</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>as written</source>
        <translation>原样</translation>
    </message>
</context>
</TS>
