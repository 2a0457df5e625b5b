<?xml version='1.0' encoding='utf-8'?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>QObject</name>
    <message>
        <location filename="../observations/ObservationsPage.cpp" line="+51" />
        <source>RA/Dec</source>
        <translation>RA/Dec</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Az/El</source>
        <translation>Az/El</translation>
    </message>
    <message>
        <location filename="../../app/console/Console.cpp" line="+50" />
        <source>Configuration %1 (%2). Devices: simulated (seed %3). Queue and event log in %4.
Keys: F1 e-stop from anywhere; Ctrl+R reset; Ctrl+E enable; Ctrl+D disable; Ctrl+H hold; Ctrl+U resume; Alt+1… pages; Ctrl+1…3 camera presets.</source>
        <translation>配置 %1（%2）。设备：仿真（种子 %3）。观测队列和事件日志位于 %4。
按键：F1 任何位置急停；Ctrl+R 复位；Ctrl+E 使能；Ctrl+D 去使能；Ctrl+H 保持；Ctrl+U 继续；Alt+1… 切换页面；Ctrl+1…3 相机视角。</translation>
    </message>
    <message>
        <location line="+12" />
        <source>Observations</source>
        <translation>观测</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Jog</source>
        <translation>点动</translation>
    </message>
    <message>
        <location line="+16" />
        <source>Replay</source>
        <translation>回放</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Settings</source>
        <translation>设置</translation>
    </message>
</context>
<context>
    <name>ReplayFigureText</name>
    <message>
        <location filename="../replay/ReplayFigureText.cpp" line="+11" />
        <source>rms</source>
        <translation>rms</translation>
    </message>
    <message>
        <location line="+2" />
        <source>peak</source>
        <translation>峰值</translation>
    </message>
    <message>
        <location line="+2" />
        <source>median</source>
        <translation>中位数</translation>
    </message>
    <message>
        <location line="+2" />
        <source>99th percentile</source>
        <translation>99 百分位</translation>
    </message>
    <message>
        <location line="+2" />
        <source>largest</source>
        <translation>最大值</translation>
    </message>
    <message>
        <location line="+6" />
        <source>no such cycle</source>
        <translation>无此周期</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%1–%2 s</source>
        <translation>%1–%2 s</translation>
    </message>
    <message>
        <location line="+15" />
        <source>Cabin position error %1, %2</source>
        <translation>馈源舱位置误差 %1，%2</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Feed position error %1, %2</source>
        <translation>馈源位置误差 %1，%2</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Feed orientation error, %1</source>
        <translation>馈源姿态误差，%1</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Planner time per step, %1</source>
        <translation>规划器单步耗时，%1</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Controller cycle time, %1</source>
        <translation>控制器周期耗时，%1</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Tracking cycles</source>
        <translation>跟踪周期数</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Cabin error reduced on the feed (worse of X, Y)</source>
        <translation>馈源处对馈源舱误差的缩减（X、Y 取较差者）</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Cabin error peak to peak, first 20 s (worst axis)</source>
        <translation>馈源舱误差峰峰值，前 20 s（最差轴）</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Feed error peak, first 20 s (worst axis)</source>
        <translation>馈源误差峰值，前 20 s（最差轴）</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Feed error peak, after 20 s (worst axis)</source>
        <translation>馈源误差峰值，20 s 后（最差轴）</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Judge-and-wait pauses</source>
        <translation>判断等待次数</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Judge-and-wait pauses, total</source>
        <translation>判断等待总时长</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Alarms</source>
        <translation>告警</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Largest step of the desired feed</source>
        <translation>期望馈源位置的最大步长</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Tracker against encoders, largest deviation</source>
        <translation>跟踪仪与编码器对比，最大偏差</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Tracker against encoders, largest change</source>
        <translation>跟踪仪与编码器对比，最大变化</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Real-time cycles timed</source>
        <translation>已计时的实时周期数</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Real-time period, median</source>
        <translation>实时周期，中位数</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Real-time overruns</source>
        <translation>实时超时次数</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Real-time jitter, 99th percentile</source>
        <translation>实时抖动，99 百分位</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Real-time jitter, largest</source>
        <translation>实时抖动，最大值</translation>
    </message>
    <message>
        <location line="+16" />
        <source>unavailable</source>
        <translation>不可用</translation>
    </message>
    <message>
        <location line="+4" />
        <source>not in the record</source>
        <translation>记录中无</translation>
    </message>
    <message>
        <location line="+3" />
        <source>tracking, %1</source>
        <translation>跟踪，%1</translation>
    </message>
    <message>
        <location line="+2" />
        <source>tracking within 20 s of the start, %1</source>
        <translation>开始后 20 s 内的跟踪，%1</translation>
    </message>
    <message>
        <location line="+4" />
        <source>tracking after the first 20 s, %1</source>
        <translation>前 20 s 之后的跟踪，%1</translation>
    </message>
    <message>
        <location line="+4" />
        <source>first 20 s from the start, preadjustment included, %1</source>
        <translation>开始后前 20 s（含预调整），%1</translation>
    </message>
    <message>
        <location line="+4" />
        <source>the whole run</source>
        <translation>整个运行</translation>
    </message>
    <message>
        <location line="+2" />
        <source>real-time control cycles</source>
        <translation>实时控制周期</translation>
    </message>
</context>
<context>
    <name>SceneView</name>
    <message>
        <location filename="../scene/SceneView.cpp" line="+31" />
        <source>OpenGL disabled by M3_SCENE_NO_OPENGL</source>
        <translation>OpenGL 已被 M3_SCENE_NO_OPENGL 禁用</translation>
    </message>
    <message>
        <location line="+6" />
        <source>no OpenGL context on the "%1" display platform</source>
        <translation>“%1”显示平台上没有 OpenGL 上下文</translation>
    </message>
    <message>
        <location line="+6" />
        <source>no OpenGL surface on the "%1" display platform</source>
        <translation>“%1”显示平台上没有 OpenGL 绘制表面</translation>
    </message>
    <message>
        <location line="+3" />
        <source>the OpenGL context cannot be made current on "%1"</source>
        <translation>无法在“%1”上激活 OpenGL 上下文</translation>
    </message>
    <message>
        <location line="+24" />
        <source>3D view unavailable</source>
        <translation>三维视图不可用</translation>
    </message>
    <message>
        <location line="+12" />
        <source>&lt;b&gt;3D view unavailable&lt;/b&gt;&lt;br&gt;%1&lt;br&gt;&lt;br&gt;The console works without it; the figures below and the other panels show the machine.&lt;br&gt;&lt;br&gt;cabin  x %2  y %3  z %4 m&lt;br&gt;feed  x %5  y %6  z %7 m</source>
        <translation>&lt;b&gt;三维视图不可用&lt;/b&gt;&lt;br&gt;%1&lt;br&gt;&lt;br&gt;控制台无需三维视图也可工作；下方的数据和其他面板显示设备状态。&lt;br&gt;&lt;br&gt;馈源舱  x %2  y %3  z %4 m&lt;br&gt;馈源  x %5  y %6  z %7 m</translation>
    </message>
</context>
<context>
    <name>m3::ui::EventRecorder</name>
    <message>
        <location filename="../status/EventRecorder.cpp" line="+13" />
        <source>warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <location line="+2" />
        <source>hold</source>
        <translation>保持</translation>
    </message>
    <message>
        <location line="+2" />
        <source>fault</source>
        <translation>故障</translation>
    </message>
    <message>
        <location line="+2" />
        <source>emergency</source>
        <translation>紧急</translation>
    </message>
    <message>
        <location line="+53" />
        <source>%1: accepted (state %2)</source>
        <translation>%1：已接受（状态 %2）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>%1: refused: %2</source>
        <translation>%1：被拒绝：%2</translation>
    </message>
    <message>
        <location line="+5" />
        <source>state %1 → %2</source>
        <translation>状态 %1 → %2</translation>
    </message>
    <message>
        <location line="+3" />
        <source>state %1</source>
        <translation>状态 %1</translation>
    </message>
    <message>
        <location line="+4" />
        <source> (%1)</source>
        <translation>（%1）</translation>
    </message>
    <message>
        <location line="+9" />
        <source>alarm %1 (%2, %3%4): %5</source>
        <translation>告警 %1（%2，%3%4）：%5</translation>
    </message>
    <message>
        <location line="+3" />
        <source>, axis %1</source>
        <translation>，轴 %1</translation>
    </message>
</context>
<context>
    <name>m3::ui::JogPage</name>
    <message>
        <location filename="../jog/JogPage.cpp" line="+28" />
        <source>Cables</source>
        <translation>索</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Legs</source>
        <translation>支腿</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Cabin (x y z)</source>
        <translation>馈源舱（x y z）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Platform (x y z)</source>
        <translation>平台（x y z）</translation>
    </message>
    <message>
        <location line="+9" />
        <source>Cable %1</source>
        <translation>索 %1</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Leg %1</source>
        <translation>支腿 %1</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Cabin %1</source>
        <translation>馈源舱 %1</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Platform %1</source>
        <translation>平台 %1</translation>
    </message>
    <message>
        <location line="+16" />
        <source>Enter commissioning mode (hold)</source>
        <translation>进入调试模式（长按）</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Jogs move single axes by hand. Only when homed and no observation runs. Press and hold to confirm</source>
        <translation>点动可手动移动单轴。仅在已回零且无观测运行时可用。长按以确认</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Leave commissioning mode</source>
        <translation>退出调试模式</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Back to operation: jogs are no longer possible (Ctrl+L)</source>
        <translation>返回运行模式：不能再点动（Ctrl+L）</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Commissioning mode state</source>
        <translation>调试模式状态</translation>
    </message>
    <message>
        <location line="+13" />
        <source>Jog %1</source>
        <translation>点动 %1</translation>
    </message>
    <message>
        <location line="+7" />
        <source>Continuous</source>
        <translation>连续</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Continuous jog</source>
        <translation>连续点动</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Moves while − or + is held (mouse, or the − / + keys)</source>
        <translation>按住 − 或 + 时运动（鼠标，或 − / + 键）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Step</source>
        <translation>步进</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Incremental jog</source>
        <translation>增量点动</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Moves one step per click</source>
        <translation>每次点击移动一步</translation>
    </message>
    <message>
        <location line="+8" />
        <source>Step size</source>
        <translation>步长</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Step of an incremental jog (from the configuration)</source>
        <translation>增量点动的步长（来自配置）</translation>
    </message>
    <message>
        <location line="+10" />
        <source>Jog speed</source>
        <translation>点动速度</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Jog speed: quadratic, fine at the slow end</source>
        <translation>点动速度：二次曲线，低速端更精细</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Axes: commanded beside actual (mm)</source>
        <translation>各轴：指令值与实际值对照（mm）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Commanded</source>
        <translation>指令值</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Actual</source>
        <translation>实际值</translation>
    </message>
    <message>
        <location line="+29" />
        <location line="+172" />
        <source>released</source>
        <translation>已松开</translation>
    </message>
    <message>
        <location line="-166" />
        <source>Jog reason</source>
        <translation>点动原因</translation>
    </message>
    <message>
        <location line="+8" />
        <location line="+44" />
        <source>jog renew</source>
        <translation>点动续期</translation>
    </message>
    <message>
        <location line="-40" />
        <source>Commissioning mode needs the machine homed (it is %1)</source>
        <translation>调试模式要求设备已回零（当前为 %1）</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Commissioning mode is not available while the queue runs</source>
        <translation>队列运行时不能进入调试模式</translation>
    </message>
    <message>
        <location line="+3" />
        <source>entered</source>
        <translation>已进入</translation>
    </message>
    <message>
        <location line="+2" />
        <source>left</source>
        <translation>已退出</translation>
    </message>
    <message>
        <location line="+2" />
        <source>kind changed</source>
        <translation>方式已更改</translation>
    </message>
    <message>
        <location line="+5" />
        <source>mode changed</source>
        <translation>模式已更改</translation>
    </message>
    <message>
        <location line="-35" />
        <location line="+41" />
        <location line="+3" />
        <source>focus lost</source>
        <translation>失去焦点</translation>
    </message>
    <message>
        <location line="+5" />
        <source>jog</source>
        <translation>点动</translation>
    </message>
    <message>
        <location line="+41" />
        <source>%1 minus</source>
        <translation>%1 负向</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%1 plus</source>
        <translation>%1 正向</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%1: shorter / towards −. Hold to move (or the − key)</source>
        <translation>%1：缩短 / 向 − 方向。按住以运动（或按 − 键）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%1: longer / towards +. Hold to move (or the + key)</source>
        <translation>%1：伸长 / 向 + 方向。按住以运动（或按 + 键）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%1 commanded</source>
        <translation>%1 指令值</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%1 actual</source>
        <translation>%1 实际值</translation>
    </message>
    <message>
        <location line="+4" />
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+3" />
        <source>%1 mm/s</source>
        <translation>%1 mm/s</translation>
    </message>
    <message>
        <location line="+17" />
        <source>commissioning mode left</source>
        <translation>已退出调试模式</translation>
    </message>
    <message>
        <location line="+2" />
        <source>COMMISSIONING MODE: jogs move the machine by hand</source>
        <translation>调试模式：点动可手动移动设备</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Operation mode: jogs are locked</source>
        <translation>运行模式：点动已锁定</translation>
    </message>
    <message>
        <location line="+15" />
        <source>jog %1 %2</source>
        <translation>点动 %1 %2</translation>
    </message>
    <message>
        <location line="+6" />
        <source>jog %1 step %2 mm</source>
        <translation>点动 %1 步进 %2 mm</translation>
    </message>
    <message>
        <location line="-89" />
        <location line="+96" />
        <source>jog stop</source>
        <translation>点动停止</translation>
    </message>
    <message>
        <location line="+30" />
        <source>page left</source>
        <translation>已离开页面</translation>
    </message>
    <message>
        <location line="+9" />
        <source>the machine left Homed: %1</source>
        <translation>设备已离开回零状态：%1</translation>
    </message>
    <message>
        <location line="+2" />
        <source>alarm: %1</source>
        <translation>告警：%1</translation>
    </message>
</context>
<context>
    <name>m3::ui::LivePlot</name>
    <message>
        <location filename="../plots/LivePlot.cpp" line="+60" />
        <source>%1: the mouse wheel zooms the time axis, a rectangle dragged with the left button zooms to it, a double-click returns to the live window</source>
        <translation>%1：滚轮缩放时间轴，左键拖出矩形放大该区域，双击返回实时窗口</translation>
    </message>
    <message>
        <location line="+12" />
        <source>Time (s)</source>
        <translation>时间（s）</translation>
    </message>
</context>
<context>
    <name>m3::ui::MachineClient</name>
    <message>
        <location filename="../console/MachineClient.cpp" line="+88" />
        <source>E-stop</source>
        <translation>急停</translation>
    </message>
</context>
<context>
    <name>m3::ui::MainWindow</name>
    <message>
        <location filename="../console/MainWindow.cpp" line="+25" />
        <source>M3 feed support — %1</source>
        <translation>M3 馈源支撑 — %1</translation>
    </message>
    <message>
        <location line="+15" />
        <source>Console pages</source>
        <translation>控制台页面</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Last command reply</source>
        <translation>最近一条指令的应答</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Operate</source>
        <translation>运行</translation>
    </message>
    <message>
        <location line="+7" />
        <source>simulated devices</source>
        <translation>仿真设备</translation>
    </message>
    <message>
        <location line="+22" />
        <source>%1 (Alt+%2)</source>
        <translation>%1（Alt+%2）</translation>
    </message>
    <message>
        <location line="+35" />
        <source>all devices simulated; simulated UTC %1</source>
        <translation>全部设备为仿真；仿真 UTC %1</translation>
    </message>
    <message>
        <location line="+8" />
        <source>%1 %2: accepted</source>
        <translation>%1 %2：已接受</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%1 %2: refused — %3</source>
        <translation>%1 %2：被拒绝 — %3</translation>
    </message>
</context>
<context>
    <name>m3::ui::ObservationsPage</name>
    <message>
        <location filename="../observations/ObservationsPage.cpp" line="+15" />
        <source>Observations</source>
        <translation>观测</translation>
    </message>
    <message>
        <location line="+46" />
        <source>Sources</source>
        <translation>射电源</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Search sources</source>
        <translation>搜索源</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Filter the catalogue by name, coordinates, type or notes (Ctrl+F)</source>
        <translation>按名称、坐标、类型或备注筛选源表（Ctrl+F）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Search (name, RA/Dec, type, notes)</source>
        <translation>搜索（名称、RA/Dec、类型、备注）</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Source list</source>
        <translation>源列表</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The catalogue's sources and those given by coordinates; select one to see its visibility</source>
        <translation>源表中的源及按坐标添加的源；选中一个以查看其可见性</translation>
    </message>
    <message>
        <location line="+3" />
        <location line="+27" />
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <location line="-27" />
        <source>RA (deg)</source>
        <translation>RA（度）</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Dec (deg)</source>
        <translation>Dec（度）</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Type</source>
        <translation>类型</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Notes</source>
        <translation>备注</translation>
    </message>
    <message>
        <location line="+8" />
        <source>Add by coordinates (ICRS J2000, degrees)</source>
        <translation>按坐标添加（ICRS J2000，度）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Source name</source>
        <translation>源名称</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The new source's name (empty: named by its coordinates)</source>
        <translation>新源的名称（留空：以坐标命名）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Right ascension</source>
        <translation>赤经</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Right ascension in degrees, 0 &lt;= RA &lt; 360 (as m3ctl --ra)</source>
        <translation>赤经，单位度，0 &lt;= RA &lt; 360（同 m3ctl --ra）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Declination</source>
        <translation>赤纬</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Declination in degrees, -90 .. 90 (as m3ctl --dec)</source>
        <translation>赤纬，单位度，-90 .. 90（同 m3ctl --dec）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Add source</source>
        <translation>添加源</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Add source by coordinates</source>
        <translation>按坐标添加源</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Put the source into the list and select it (Return in a field)</source>
        <translation>将源加入列表并选中（在输入框中按 Return）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Coordinate error</source>
        <translation>坐标错误</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Why the coordinates were refused</source>
        <translation>坐标被拒绝的原因</translation>
    </message>
    <message>
        <location line="+8" />
        <source>RA</source>
        <translation>RA</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Dec</source>
        <translation>Dec</translation>
    </message>
    <message>
        <location line="+14" />
        <source>Visibility summary</source>
        <translation>可见性概要</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The windows in which the selected source may be observed</source>
        <translation>所选源可观测的时间窗</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Observation</source>
        <translation>观测</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Observing mode</source>
        <translation>观测模式</translation>
    </message>
    <message>
        <location line="+1" />
        <source>track: hold the source; drift: park the feed where it passes; on-off: on and off the source in turn; OTF: an on-the-fly map</source>
        <translation>跟踪：持续对准源；漂移扫描：馈源停在源经过处；开关源：交替指向源和关源位置；OTF：动态扫描成图</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Track</source>
        <translation>跟踪</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Drift</source>
        <translation>漂移</translation>
    </message>
    <message>
        <location line="+1" />
        <source>On-off</source>
        <translation>开关源</translation>
    </message>
    <message>
        <location line="+1" />
        <source>OTF map</source>
        <translation>OTF 成图</translation>
    </message>
    <message>
        <location line="+3" />
        <location line="+79" />
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <location line="-78" />
        <source>When the observation starts: now plus the margin (the machine's UTC), at a UTC instant, or as soon as the source is visible</source>
        <translation>观测开始时间：当前加余量（设备 UTC）、指定 UTC 时刻，或源一可见即开始</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Now + margin</source>
        <translation>当前 + 余量</translation>
    </message>
    <message>
        <location line="+1" />
        <source>At UTC</source>
        <translation>指定 UTC</translation>
    </message>
    <message>
        <location line="+1" />
        <source>As soon as visible</source>
        <translation>可见即开始</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Start margin</source>
        <translation>开始余量</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Seconds from now to the start (room for the slew and the preadjustment)</source>
        <translation>从现在到开始的秒数（留出换源和预调整的时间）</translation>
    </message>
    <message>
        <location line="+4" />
        <location line="+5" />
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="-3" />
        <source>Start UTC</source>
        <translation>开始 UTC</translation>
    </message>
    <message>
        <location line="+1" />
        <source>ISO 8601 with its zone, e.g. 2026-12-18T01:05:00Z (a time without a zone is refused)</source>
        <translation>带时区的 ISO 8601，例如 2026-12-18T01:05:00Z（不带时区的时间将被拒绝）</translation>
    </message>
    <message>
        <location line="+2" />
        <location line="+63" />
        <source>Duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <location line="-62" />
        <source>Seconds on source (on-off: all phases; OTF: the window the map must fit in)</source>
        <translation>在源上的秒数（开关源：全部阶段；OTF：成图须在其内完成的时间窗）</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Mode parameters</source>
        <translation>模式参数</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The parameters of the chosen mode</source>
        <translation>所选模式的参数</translation>
    </message>
    <message>
        <location line="+1" />
        <source>No further parameters</source>
        <translation>无其他参数</translation>
    </message>
    <message>
        <location line="+2" />
        <location line="+16" />
        <location line="+2" />
        <location line="+2" />
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="-20" />
        <location line="+9" />
        <source>Off offset</source>
        <translation>关源偏移</translation>
    </message>
    <message>
        <location line="-8" />
        <source>The off position's offset from the source (deg, a true angle; not 0)</source>
        <translation>关源位置相对源的偏移（度，真实角距；不能为 0）</translation>
    </message>
    <message>
        <location line="+2" />
        <location line="+7" />
        <source>Off frame</source>
        <translation>关源坐标系</translation>
    </message>
    <message>
        <location line="-6" />
        <source>Offset in RA (RA/Dec) or in azimuth (Az/El)</source>
        <translation>沿赤经（RA/Dec）或沿方位角（Az/El）偏移</translation>
    </message>
    <message>
        <location line="+1" />
        <location line="+6" />
        <source>Cycles</source>
        <translation>循环数</translation>
    </message>
    <message>
        <location line="-6" />
        <source>On + off pairs</source>
        <translation>开源 + 关源的对数</translation>
    </message>
    <message>
        <location line="+9" />
        <source>Map frame</source>
        <translation>成图坐标系</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Rows along RA (RA/Dec) or azimuth (Az/El)</source>
        <translation>扫描行沿赤经（RA/Dec）或方位角（Az/El）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Map width</source>
        <translation>成图宽度</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Extent along the rows (deg)</source>
        <translation>沿行方向的范围（度）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Map height</source>
        <translation>成图高度</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Extent across the rows (deg)</source>
        <translation>垂直于行方向的范围（度）</translation>
    </message>
    <message>
        <location line="+2" />
        <location line="+7" />
        <source>Row spacing</source>
        <translation>行间距</translation>
    </message>
    <message>
        <location line="-7" />
        <source>Between rows (deg)</source>
        <translation>相邻行之间（度）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>°/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <location line="+1" />
        <location line="+6" />
        <source>Scan speed</source>
        <translation>扫描速度</translation>
    </message>
    <message>
        <location line="-6" />
        <source>Along a row (deg/s on the sky)</source>
        <translation>沿行方向（天球上，度/秒）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Frame</source>
        <translation>坐标系</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Width</source>
        <translation>宽度</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Height</source>
        <translation>高度</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Preview path</source>
        <translation>预览路径</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Show the feed's path for this observation in the 3D view (Ctrl+P)</source>
        <translation>在三维视图中显示该观测的馈源路径（Ctrl+P）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Add to queue</source>
        <translation>加入队列</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Add the observation at the end of the queue; the core checks it (Ctrl+Return)</source>
        <translation>将观测加到队列末尾，由核心进行检查（Ctrl+Return）</translation>
    </message>
    <message>
        <location line="+6" />
        <source>Preview status</source>
        <translation>预览状态</translation>
    </message>
    <message>
        <location line="+0" />
        <source>The preview's outcome</source>
        <translation>预览结果</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Add status</source>
        <translation>添加状态</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The add's outcome, with the core's reason when it was refused</source>
        <translation>添加结果；被拒绝时附核心给出的原因</translation>
    </message>
    <message>
        <location line="+8" />
        <source>Mode</source>
        <translation>模式</translation>
    </message>
    <message>
        <location line="+27" />
        <source>by coordinates</source>
        <translation>按坐标</translation>
    </message>
    <message>
        <location line="+76" />
        <source>Select a source to see its visibility</source>
        <translation>选中一个源以查看其可见性</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Computing the visibility of %1 …</source>
        <translation>正在计算 %1 的可见性…</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Computing …</source>
        <translation>正在计算…</translation>
    </message>
    <message>
        <location line="+9" />
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location line="+3" />
        <source>%1 is not observable between %2 and %3 (zenith-angle limit %4°, at least %5° from the Sun)</source>
        <translation>%1 在 %2 至 %3 之间不可观测（天顶角限制 %4°，距太阳至少 %5°）</translation>
    </message>
    <message>
        <location line="+9" />
        <source>%1 – %2</source>
        <translation>%1 – %2</translation>
    </message>
    <message>
        <location line="+2" />
        <source>%1 observable %2 (zenith-angle limit %3°)</source>
        <translation>%1 可观测 %2（天顶角限制 %3°）</translation>
    </message>
    <message>
        <location line="+13" />
        <source>Select a source first</source>
        <translation>请先选择一个源</translation>
    </message>
    <message>
        <location line="+13" />
        <source>Start: %1</source>
        <translation>开始：%1</translation>
    </message>
    <message>
        <location line="+12" />
        <source>Off offset: 0 puts the off position on the source</source>
        <translation>关源偏移：为 0 时关源位置与源重合</translation>
    </message>
    <message>
        <location line="+22" />
        <source>add %1 %2</source>
        <translation>添加 %1 %2</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Checking %1 …</source>
        <translation>正在检查 %1…</translation>
    </message>
    <message>
        <location line="+8" />
        <source>Added observation %1 (%2)</source>
        <translation>已添加观测 %1（%2）</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Refused (%1): %2</source>
        <translation>被拒绝（%1）：%2</translation>
    </message>
    <message>
        <location line="+13" />
        <source>Planning the path …</source>
        <translation>正在规划路径…</translation>
    </message>
    <message>
        <location line="+7" />
        <source>No path: %1</source>
        <translation>无路径：%1</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Path of %1 points from %2 shown in the 3D view</source>
        <translation>已在三维视图中显示自 %2 起共 %1 个点的路径</translation>
    </message>
    <message>
        <location line="+26" />
        <location line="+1" />
        <source>as soon as visible</source>
        <translation>可见即开始</translation>
    </message>
</context>
<context>
    <name>m3::ui::OperatePage</name>
    <message>
        <location filename="../console/OperatePage.cpp" line="+28" />
        <source>3D view of towers, cables, cabin and feed</source>
        <translation>支撑塔、索、馈源舱和馈源的三维视图</translation>
    </message>
    <message>
        <location line="+9" />
        <source>Overview</source>
        <translation>全景</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cabin close-up</source>
        <translation>馈源舱近景</translation>
    </message>
    <message>
        <location line="+1" />
        <source>From below</source>
        <translation>仰视</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Camera: %1</source>
        <translation>相机：%1</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Camera preset %1 (%2). Right-drag orbits, left-drag pans, the wheel zooms</source>
        <translation>相机视角 %1（%2）。右键拖动旋转，左键拖动平移，滚轮缩放</translation>
    </message>
    <message>
        <location line="+11" />
        <source>Cabin and feed readout</source>
        <translation>馈源舱与馈源读数</translation>
    </message>
    <message>
        <location line="+62" />
        <source>Cabin (tracker)  x %1  y %2  z %3 m   ψ %4  φ %5  θ %6 °</source>
        <translation>馈源舱（跟踪仪）  x %1  y %2  z %3 m   ψ %4  φ %5  θ %6 °</translation>
    </message>
    <message>
        <location line="+7" />
        <source>Cabin: no tracker sample yet</source>
        <translation>馈源舱：尚无跟踪仪数据</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Feed (desired)  x %1  y %2  z %3 m</source>
        <translation>馈源（期望）  x %1  y %2  z %3 m</translation>
    </message>
    <message>
        <location line="+7" />
        <source>SIMULATION truth: feed error %1 mm</source>
        <translation>仿真真值：馈源误差 %1 mm</translation>
    </message>
</context>
<context>
    <name>m3::ui::PlotsPage</name>
    <message>
        <location filename="../plots/PlotsPage.cpp" line="+39" />
        <source>10 s</source>
        <translation>10 s</translation>
    </message>
    <message>
        <location line="+1" />
        <source>30 s</source>
        <translation>30 s</translation>
    </message>
    <message>
        <location line="+1" />
        <source>1 min</source>
        <translation>1 min</translation>
    </message>
    <message>
        <location line="+1" />
        <source>5 min</source>
        <translation>5 min</translation>
    </message>
    <message>
        <location line="+1" />
        <source>15 min</source>
        <translation>15 min</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Whole run</source>
        <translation>整个运行</translation>
    </message>
    <message>
        <location line="+31" />
        <source>Live plots</source>
        <translation>实时曲线</translation>
    </message>
    <message>
        <location line="+26" />
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cabin position error</source>
        <translation>馈源舱位置误差</translation>
    </message>
    <message>
        <location line="+0" />
        <location line="+1" />
        <source>Error (mm)</source>
        <translation>误差（mm）</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Feed position error</source>
        <translation>馈源位置误差</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Feed orientation error</source>
        <translation>馈源姿态误差</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Error (′)</source>
        <translation>误差（′）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Orientation</source>
        <translation>姿态</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cable tensions</source>
        <translation>索张力</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Tension (N)</source>
        <translation>张力（N）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Leg strokes</source>
        <translation>支腿行程</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Stroke (m)</source>
        <translation>行程（m）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Cable %1</source>
        <translation>索 %1</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Leg %1</source>
        <translation>支腿 %1</translation>
    </message>
    <message>
        <location line="+2" />
        <source>θ and the planner's time</source>
        <translation>θ 与规划器耗时</translation>
    </message>
    <message>
        <location line="+0" />
        <source>θ (°)</source>
        <translation>θ（°）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>θ</source>
        <translation>θ</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Planner time</source>
        <translation>规划耗时</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Planner time (ms)</source>
        <translation>规划耗时（ms）</translation>
    </message>
    <message>
        <location line="+8" />
        <source>&amp;Window:</source>
        <translation>窗口(&amp;W)：</translation>
    </message>
    <message>
        <location line="+7" />
        <source>Time window</source>
        <translation>时间窗</translation>
    </message>
    <message>
        <location line="+1" />
        <source>How much of the run the charts show, up to now (Alt+W)</source>
        <translation>图表显示截至当前的多长一段运行（Alt+W）</translation>
    </message>
    <message>
        <location line="+4" />
        <location line="+109" />
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <location line="-107" />
        <source>Pause or resume the plots</source>
        <translation>暂停或继续曲线</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Freeze the charts; the data are still recorded and shown on Resume (Space)</source>
        <translation>冻结图表；数据仍在记录，继续时显示（Space）</translation>
    </message>
    <message>
        <location line="+3" />
        <location line="+1" />
        <source>Reset zoom</source>
        <translation>重置缩放</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Back to the live window after zooming with the wheel or a rectangle (Ctrl+0)</source>
        <translation>用滚轮或矩形缩放后返回实时窗口（Ctrl+0）</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Export PNG…</source>
        <translation>导出 PNG…</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Export the plots as a PNG image</source>
        <translation>将曲线导出为 PNG 图像</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Save the charts as shown, as a PNG image (Ctrl+Shift+P)</source>
        <translation>按当前显示将图表保存为 PNG 图像（Ctrl+Shift+P）</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Export CSV…</source>
        <translation>导出 CSV…</translation>
    </message>
    <message>
        <location line="+1" />
        <location line="+212" />
        <source>Export the samples as CSV</source>
        <translation>将采样数据导出为 CSV</translation>
    </message>
    <message>
        <location line="-210" />
        <source>Save every sample of the shown time range, at full rate, as CSV (Ctrl+Shift+C)</source>
        <translation>以全采样率将所示时间范围内的全部采样保存为 CSV（Ctrl+Shift+C）</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Plots status</source>
        <translation>曲线状态</translation>
    </message>
    <message>
        <location line="+83" />
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Paused: the data are still recorded</source>
        <translation>已暂停：数据仍在记录</translation>
    </message>
    <message>
        <location line="+113" />
        <source>Export the plots as PNG</source>
        <translation>将曲线导出为 PNG</translation>
    </message>
    <message>
        <location line="+1" />
        <source>PNG images (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Export PNG</source>
        <translation>导出 PNG</translation>
    </message>
    <message>
        <location line="+0" />
        <location line="+9" />
        <source>Could not write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <location line="-3" />
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Export CSV</source>
        <translation>导出 CSV</translation>
    </message>
</context>
<context>
    <name>m3::ui::QueueView</name>
    <message>
        <location filename="../observations/QueueView.cpp" line="+18" />
        <source>Queued</source>
        <translation>已排队</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Waiting</source>
        <translation>等待中</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Slewing</source>
        <translation>换源中</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Preadjusting</source>
        <translation>预调整中</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Observing</source>
        <translation>观测中</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Completed</source>
        <translation>已完成</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Skipped</source>
        <translation>已跳过</translation>
    </message>
    <message>
        <location line="+54" />
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <location line="+9" />
        <source>Observation queue</source>
        <translation>观测队列</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Queue entries</source>
        <translation>队列条目</translation>
    </message>
    <message>
        <location line="+2" />
        <source>The observation queue: drag a queued entry onto another to move it there (or Alt+Up / Alt+Down)</source>
        <translation>观测队列：将排队条目拖到另一条目上即可移至该处（或 Alt+Up / Alt+Down）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location line="+0" />
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Source</source>
        <translation>源</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Mode</source>
        <translation>模式</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Planned start (UTC)</source>
        <translation>计划开始（UTC）</translation>
    </message>
    <message>
        <location line="+0" />
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Reason</source>
        <translation>原因</translation>
    </message>
    <message>
        <location line="+15" />
        <location line="+229" />
        <source>Run queue</source>
        <translation>运行队列</translation>
    </message>
    <message>
        <location line="-228" />
        <source>Take the queued observations one after another</source>
        <translation>依次执行排队的观测</translation>
    </message>
    <message>
        <location line="+3" />
        <location line="+228" />
        <source>Stop queue</source>
        <translation>停止队列</translation>
    </message>
    <message>
        <location line="-227" />
        <source>Take no further observation (the running one goes on)</source>
        <translation>不再执行后续观测（当前观测继续）</translation>
    </message>
    <message>
        <location line="+2" />
        <location line="+228" />
        <source>Hold</source>
        <translation>保持</translation>
    </message>
    <message>
        <location line="-228" />
        <source>Hold the running observation</source>
        <translation>保持正在进行的观测</translation>
    </message>
    <message>
        <location line="+2" />
        <location line="+229" />
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <location line="-228" />
        <source>Resume the held observation where the sky is now</source>
        <translation>从天空当前位置继续被保持的观测</translation>
    </message>
    <message>
        <location line="+2" />
        <location line="+250" />
        <location line="+1" />
        <source>Abort…</source>
        <translation>中止…</translation>
    </message>
    <message>
        <location line="-250" />
        <source>Abort the running observation: press twice to confirm</source>
        <translation>中止正在进行的观测：按两次以确认</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Up</source>
        <translation>上移</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Move the selected queued observation up</source>
        <translation>将所选排队观测上移</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Down</source>
        <translation>下移</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Move the selected queued observation down</source>
        <translation>将所选排队观测下移</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Remove</source>
        <translation>移除</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Remove the selected observation from the queue</source>
        <translation>从队列中移除所选观测</translation>
    </message>
    <message>
        <location line="+13" />
        <source>Queue command status</source>
        <translation>队列指令状态</translation>
    </message>
    <message>
        <location line="+2" />
        <source>The last queue command's outcome, with the core's reason when it was refused</source>
        <translation>最近一条队列指令的结果；被拒绝时附核心给出的原因</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Runner status</source>
        <translation>执行器状态</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The queue runner: running or stopped, its phase and its last event</source>
        <translation>队列执行器：运行或停止、当前阶段及最近事件</translation>
    </message>
    <message>
        <location line="+112" />
        <source>%1 (held)</source>
        <translation>%1（已保持）</translation>
    </message>
    <message>
        <location line="+13" />
        <source>Queue running</source>
        <translation>队列运行中</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Queue stopped</source>
        <translation>队列已停止</translation>
    </message>
    <message>
        <location line="+1" />
        <source> · runner %1</source>
        <translation> · 执行器 %1</translation>
    </message>
    <message>
        <location line="+2" />
        <source> · observation %1 %2%3</source>
        <translation> · 观测 %1 %2%3</translation>
    </message>
    <message>
        <location line="+3" />
        <source> (held)</source>
        <translation>（已保持）</translation>
    </message>
    <message>
        <location line="+4" />
        <source> · halted: %1</source>
        <translation> · 已停止：%1</translation>
    </message>
    <message>
        <location line="+45" />
        <source>%1: done</source>
        <translation>%1：完成</translation>
    </message>
    <message>
        <location line="+2" />
        <source>%1 refused: %2</source>
        <translation>%1 被拒绝：%2</translation>
    </message>
    <message>
        <location line="+21" />
        <location line="+1" />
        <source>Confirm abort</source>
        <translation>确认中止</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Press Abort again within 5 s to abort observation %1</source>
        <translation>5 s 内再按一次“中止”以中止观测 %1</translation>
    </message>
    <message>
        <location line="+8" />
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <location line="+14" />
        <location line="+30" />
        <source>Move %1 up</source>
        <translation>上移 %1</translation>
    </message>
    <message>
        <location line="-24" />
        <location line="+24" />
        <source>Move %1 down</source>
        <translation>下移 %1</translation>
    </message>
    <message>
        <location line="-18" />
        <source>Remove %1</source>
        <translation>移除 %1</translation>
    </message>
    <message>
        <location line="+12" />
        <source>Move refused: only queued observations move, among themselves</source>
        <translation>移动被拒绝：只有排队中的观测可以相互调换位置</translation>
    </message>
</context>
<context>
    <name>m3::ui::ReplayPage</name>
    <message>
        <location filename="../replay/ReplayPage.cpp" line="+45" />
        <source>Replay of a recorded run</source>
        <translation>已记录运行的回放</translation>
    </message>
    <message>
        <location line="+14" />
        <source>Open…</source>
        <translation>打开…</translation>
    </message>
    <message>
        <location line="+1" />
        <location line="+128" />
        <source>Open a run record</source>
        <translation>打开运行记录</translation>
    </message>
    <message>
        <location line="-127" />
        <source>Open a recorded run (run.sqlite) to replay (Ctrl+O)</source>
        <translation>打开已记录的运行（run.sqlite）进行回放（Ctrl+O）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>No run open.</source>
        <translation>未打开运行记录。</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Replay status</source>
        <translation>回放状态</translation>
    </message>
    <message>
        <location line="+14" />
        <source>Run name</source>
        <translation>运行名称</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Run configuration</source>
        <translation>运行配置</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Run start (UTC)</source>
        <translation>运行开始（UTC）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Run duration</source>
        <translation>运行时长</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Record notes</source>
        <translation>记录说明</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Run:</source>
        <translation>运行：</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Configuration:</source>
        <translation>配置：</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Start (UTC):</source>
        <translation>开始（UTC）：</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Duration:</source>
        <translation>时长：</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Record:</source>
        <translation>记录：</translation>
    </message>
    <message>
        <location line="+5" />
        <source>3D view of the machine at the replayed time</source>
        <translation>回放时刻设备的三维视图</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Run figures, recomputed from the record</source>
        <translation>运行指标（由记录重新计算）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>The run's figures computed from its record with the summary's definitions; hover a value for its full precision</source>
        <translation>按运行概要的定义由记录计算的运行指标；鼠标悬停数值可查看完整精度</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Figure</source>
        <translation>指标</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Value</source>
        <translation>数值</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Window</source>
        <translation>时间窗</translation>
    </message>
    <message>
        <location line="+16" />
        <source>Plots of the recorded run</source>
        <translation>已记录运行的曲线</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Cursor: —</source>
        <translation>光标：—</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Plot cursor time</source>
        <translation>曲线光标时刻</translation>
    </message>
    <message>
        <location line="+7" />
        <location line="+196" />
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <location line="-195" />
        <source>Play or pause the replay</source>
        <translation>播放或暂停回放</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Play or pause the replay (Space)</source>
        <translation>播放或暂停回放（Space）</translation>
    </message>
    <message>
        <location line="+4" />
        <source>1×</source>
        <translation>1×</translation>
    </message>
    <message>
        <location line="+1" />
        <source>10×</source>
        <translation>10×</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Replay speed</source>
        <translation>回放速度</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Replay speed against the recorded time (1: 1×, 0: 10×)</source>
        <translation>相对记录时间的回放速度（1：1×，0：10×）</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Replayed time</source>
        <translation>回放时刻</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Scrub through the run (Left/Right: 0.1 s, Page Up/Down: 1 s, Home/End: start/end)</source>
        <translation>拖动浏览运行（Left/Right：0.1 s，Page Up/Down：1 s，Home/End：开头/结尾）</translation>
    </message>
    <message>
        <location line="+6" />
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Replayed time readout</source>
        <translation>回放时刻读数</translation>
    </message>
    <message>
        <location line="+35" />
        <source>Run records (run.sqlite *.sqlite);;All files (*)</source>
        <translation>运行记录 (run.sqlite *.sqlite);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+10" />
        <source>Not opened: %1</source>
        <translation>未打开：%1</translation>
    </message>
    <message>
        <location line="+10" />
        <source>Replaying %1</source>
        <translation>正在回放 %1</translation>
    </message>
    <message>
        <location line="+25" />
        <source>%1 s recorded (controller time %2 s to %3 s)</source>
        <translation>已记录 %1 s（控制器时间 %2 s 至 %3 s）</translation>
    </message>
    <message>
        <location line="+5" />
        <source>not closed (the run was killed): read as far as committed</source>
        <translation>未正常关闭（运行被强制终止）：已读取到最后提交处</translation>
    </message>
    <message>
        <location line="+2" />
        <source>rows left out or dropped: the figures are estimates from the rows kept</source>
        <translation>部分行被省略或丢弃：指标为根据保留行得出的估计值</translation>
    </message>
    <message>
        <location line="+2" />
        <source>cable lengths and tensions are not recorded: the cables are drawn from the statics at the recorded cabin pose</source>
        <translation>未记录索长和张力：索按记录的馈源舱位姿由静力学计算绘制</translation>
    </message>
    <message>
        <location line="+14" />
        <source>summary.json: %1</source>
        <translation>summary.json：%1</translation>
    </message>
    <message>
        <location line="+8" />
        <source>Not in the record: %1</source>
        <translation>记录中无：%1</translation>
    </message>
    <message>
        <location line="+31" />
        <source>t = %1 s of %2 s · %3</source>
        <translation>t = %1 s / %2 s · %3</translation>
    </message>
    <message>
        <location line="+6" />
        <source> · feed error %1, %2, %3 mm</source>
        <translation> · 馈源误差 %1，%2，%3 mm</translation>
    </message>
    <message>
        <location line="+6" />
        <source>Cursor: controller time %1 s</source>
        <translation>光标：控制器时间 %1 s</translation>
    </message>
    <message>
        <location line="+8" />
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
</context>
<context>
    <name>m3::ui::SettingsPage</name>
    <message>
        <location filename="../console/SettingsPage.cpp" line="+16" />
        <source>Dark (control room at night)</source>
        <translation>深色（夜间控制室）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Light</source>
        <translation>浅色</translation>
    </message>
    <message>
        <location line="+3" />
        <location line="+2" />
        <source>Theme</source>
        <translation>主题</translation>
    </message>
    <message>
        <location line="-1" />
        <source>The console's colours; applied at once</source>
        <translation>控制台配色；立即生效</translation>
    </message>
    <message>
        <location line="+11" />
        <source>Follow the system (%1)</source>
        <translation>跟随系统（%1）</translation>
    </message>
    <message>
        <location line="+7" />
        <location line="+2" />
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <location line="-1" />
        <source>The console's language; applied at the next start</source>
        <translation>控制台语言；下次启动时生效</translation>
    </message>
    <message>
        <location line="+7" />
        <source>The language changes at the next start of the console.</source>
        <translation>语言将在控制台下次启动时更改。</translation>
    </message>
    <message>
        <location line="+7" />
        <source>Machine</source>
        <translation>设备</translation>
    </message>
</context>
<context>
    <name>m3::ui::SimulationBanner</name>
    <message>
        <location filename="../console/SimulationBanner.cpp" line="+11" />
        <source>Simulation mode</source>
        <translation>仿真模式</translation>
    </message>
    <message>
        <location line="+8" />
        <source>SIMULATION — %1</source>
        <translation>仿真 — %1</translation>
    </message>
</context>
<context>
    <name>m3::ui::SkyClock</name>
    <message>
        <location filename="../console/SkyClock.cpp" line="+21" />
        <source>UTC and local sidereal time</source>
        <translation>UTC 与地方恒星时</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The machine's clock: the simulated UTC when rehearsing</source>
        <translation>设备时钟：演练时为仿真 UTC</translation>
    </message>
    <message>
        <location line="+15" />
        <source>UTC —  LST —</source>
        <translation>UTC —  恒星时 —</translation>
    </message>
    <message>
        <location line="+5" />
        <source>UTC %1   LST %2</source>
        <translation>UTC %1   恒星时 %2</translation>
    </message>
</context>
<context>
    <name>m3::ui::StateStrip</name>
    <message>
        <location filename="../console/StateStrip.cpp" line="+109" />
        <source>reset</source>
        <translation>复位</translation>
    </message>
    <message>
        <location line="+2" />
        <source>enable</source>
        <translation>使能</translation>
    </message>
    <message>
        <location line="+2" />
        <source>disable</source>
        <translation>去使能</translation>
    </message>
    <message>
        <location line="+2" />
        <source>home</source>
        <translation>回零</translation>
    </message>
    <message>
        <location line="+4" />
        <source>hold</source>
        <translation>保持</translation>
    </message>
    <message>
        <location line="+3" />
        <source>resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <location line="+3" />
        <source>abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <location line="+12" />
        <source>E-stop</source>
        <translation>急停</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Disabled</source>
        <translation>未使能</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Enabled</source>
        <translation>已使能</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Homed</source>
        <translation>已回零</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Ready</source>
        <translation>就绪</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Observing</source>
        <translation>观测中</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Machine stage %1</source>
        <translation>设备阶段 %1</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Reset</source>
        <translation>复位</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Release the e-stop latch or clear a fault (Ctrl+R)</source>
        <translation>解除急停锁定或清除故障（Ctrl+R）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Enable</source>
        <translation>使能</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Power the drives (Ctrl+E)</source>
        <translation>驱动器上电（Ctrl+E）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Disable</source>
        <translation>去使能</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Drives off, brakes on (Ctrl+D)</source>
        <translation>驱动器断电，制动器抱闸（Ctrl+D）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Home (hold)</source>
        <translation>回零（长按）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Home the winches and legs: the machine moves. Press and hold to confirm</source>
        <translation>卷扬机和支腿回零：设备将运动。长按以确认</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Hold</source>
        <translation>保持</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Hold the running observation where it is (Ctrl+H)</source>
        <translation>使正在进行的观测停在当前位置（Ctrl+H）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Resume the held observation where the sky is now (Ctrl+U)</source>
        <translation>从天空当前位置继续被保持的观测（Ctrl+U）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Abort (hold)</source>
        <translation>中止（长按）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Abort the running observation. Press and hold to confirm</source>
        <translation>中止正在进行的观测。长按以确认</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Machine state reason</source>
        <translation>设备状态原因</translation>
    </message>
    <message>
        <location line="+31" />
        <source>The control loop stopped: %1</source>
        <translation>控制回路已停止：%1</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Homing the winches and legs…</source>
        <translation>卷扬机和支腿回零中…</translation>
    </message>
    <message>
        <location line="+9" />
        <source>%1 refused: %2</source>
        <translation>%1 被拒绝：%2</translation>
    </message>
</context>
<context>
    <name>m3::ui::StatusPage</name>
    <message>
        <location filename="../status/StatusPage.cpp" line="+71" />
        <source>Select all rows</source>
        <translation>全选</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Select every row of the table</source>
        <translation>选中表格的所有行</translation>
    </message>
    <message>
        <location line="+17" />
        <source>cable drives</source>
        <translation>索驱动</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Stewart controller</source>
        <translation>Stewart 控制器</translation>
    </message>
    <message>
        <location line="+2" />
        <source>laser tracker</source>
        <translation>激光跟踪仪</translation>
    </message>
    <message>
        <location line="+8" />
        <source>off (no answer)</source>
        <translation>关闭（无应答）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>stuck</source>
        <translation>卡死</translation>
    </message>
    <message>
        <location line="+2" />
        <source>garbage</source>
        <translation>无效数据</translation>
    </message>
    <message>
        <location line="+2" />
        <source>wrong (offset)</source>
        <translation>错误（偏置）</translation>
    </message>
    <message>
        <location line="+2" />
        <source>delayed</source>
        <translation>延迟</translation>
    </message>
    <message>
        <location line="+2" />
        <source>intermittent</source>
        <translation>间歇</translation>
    </message>
    <message>
        <location line="+2" />
        <source>winch drive fault</source>
        <translation>卷扬机驱动故障</translation>
    </message>
    <message>
        <location line="+2" />
        <source>leg overload</source>
        <translation>支腿过载</translation>
    </message>
    <message>
        <location line="+2" />
        <source>beam break</source>
        <translation>断光</translation>
    </message>
    <message>
        <location line="+8" />
        <source>locked</source>
        <translation>已锁定</translation>
    </message>
    <message>
        <location line="+2" />
        <source>beam broken</source>
        <translation>断光</translation>
    </message>
    <message>
        <location line="+2" />
        <source>searching</source>
        <translation>搜索中</translation>
    </message>
    <message>
        <location line="+7" />
        <source>warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <location line="+2" />
        <source>hold</source>
        <translation>保持</translation>
    </message>
    <message>
        <location line="+2" />
        <source>fault</source>
        <translation>故障</translation>
    </message>
    <message>
        <location line="+2" />
        <source>emergency</source>
        <translation>紧急</translation>
    </message>
    <message>
        <location line="+10" />
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <location line="+15" />
        <source>Event log: %1</source>
        <translation>事件日志：%1</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Event log not kept (%1)</source>
        <translation>未保存事件日志（%1）</translation>
    </message>
    <message>
        <location line="+30" />
        <location line="+3" />
        <source>Cables and winches</source>
        <translation>索与卷扬机</translation>
    </message>
    <message>
        <location line="-2" />
        <source>Tension (N)</source>
        <translation>张力（N）</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Drive</source>
        <translation>驱动</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Fault</source>
        <translation>故障</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Moving</source>
        <translation>运动</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Pending pulses</source>
        <translation>待发脉冲</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Per cable: the controller's tension (its plan's, as the supervisor checks it), the winch drive powered, its fault bits, whether it moves, the pulses the card still has to emit</source>
        <translation>每根索：控制器的张力（即监控器所校核的规划值）、卷扬机驱动是否上电、其故障位、是否在运动、运动控制卡尚待发出的脉冲数</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Cable %1</source>
        <translation>索 %1</translation>
    </message>
    <message>
        <location line="+8" />
        <location line="+3" />
        <source>Platform legs</source>
        <translation>平台支腿</translation>
    </message>
    <message>
        <location line="-2" />
        <source>Stroke (m)</source>
        <translation>行程（m）</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Setpoint (m)</source>
        <translation>设定值（m）</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Following error (mm)</source>
        <translation>跟随误差（mm）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Fault bits</source>
        <translation>故障位</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Per leg: the measured length (joint to joint), the last setpoint the supervisor passed, setpoint minus measured, the motion controller's fault bits</source>
        <translation>每条支腿：实测长度（铰点间）、监控器下发的最近设定值、设定值减实测值、运动控制器的故障位</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Leg %1</source>
        <translation>支腿 %1</translation>
    </message>
    <message>
        <location line="+8" />
        <source>Machine, tracker, loop and planner</source>
        <translation>设备、跟踪仪、控制回路与规划器</translation>
    </message>
    <message>
        <location line="+4" />
        <location line="+318" />
        <location line="+28" />
        <location line="+5" />
        <location line="+19" />
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <location line="-366" />
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <location line="+0" />
        <source>The supervisor's state and its reason</source>
        <translation>监控器的状态及原因</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Tracker lock</source>
        <translation>跟踪仪锁定</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The laser tracker's lock on the cabin's target</source>
        <translation>激光跟踪仪对馈源舱靶标的锁定</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Tracker rate</source>
        <translation>跟踪仪测量率</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Measurements per second (locked samples) against the configured rate</source>
        <translation>每秒测量次数（锁定样本）与配置值对比</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Tracker latency</source>
        <translation>跟踪仪延迟</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Newest sample: delivery minus measurement time, and its age</source>
        <translation>最新样本：送达时间减测量时间，以及距今时长</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Loop period</source>
        <translation>回路周期</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Mean period of the control loop against its nominal period</source>
        <translation>控制回路的平均周期与标称周期对比</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Loop jitter</source>
        <translation>回路抖动</translation>
    </message>
    <message>
        <location line="+1" />
        <source>|period - nominal| at the 99th percentile and at most</source>
        <translation>|周期 - 标称| 的 99 百分位值与最大值</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Loop overruns</source>
        <translation>回路超时</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cycles that started more than 1.5 periods after the previous one</source>
        <translation>距上一周期开始超过 1.5 个周期才开始的周期数</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cycle time</source>
        <translation>周期耗时</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The cycle's own computation (world and controller), 99th percentile and maximum</source>
        <translation>周期自身的计算耗时（仿真环境与控制器），99 百分位与最大值</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Planner θ</source>
        <translation>规划器 θ</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The newest plan's rotation theta and the coarse point it is for</source>
        <translation>最新规划的旋转角 θ 及其对应的粗调点</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Tension spread</source>
        <translation>张力极差</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The newest plan's max - min cabin-end tension, and its range</source>
        <translation>最新规划中馈源舱端张力的最大值 - 最小值，及其范围</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Planning time</source>
        <translation>规划耗时</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Wall time the planner took for the newest plan</source>
        <translation>规划器计算最新规划所用的实际时间</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Judge-and-wait</source>
        <translation>判断等待</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Waits at synchronised points so far: count, total, longest, and the current one</source>
        <translation>迄今在同步点的等待：次数、总时长、最长一次及当前等待</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Alarms</source>
        <translation>告警</translation>
    </message>
    <message>
        <location line="+1" />
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location line="+0" />
        <location line="+33" />
        <source>Time (UTC)</source>
        <translation>时间（UTC）</translation>
    </message>
    <message>
        <location line="-33" />
        <source>Severity</source>
        <translation>级别</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Axis</source>
        <translation>轴</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Condition</source>
        <translation>状况</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Acknowledged</source>
        <translation>已确认</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Alarm</source>
        <translation>告警</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Alarm list</source>
        <translation>告警列表</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The newest alarms, newest first; unacknowledged ones in bold red</source>
        <translation>最新告警，最新的在前；未确认的以红色粗体显示</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Unacknowledged alarms</source>
        <translation>未确认告警</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Alarms nobody has acknowledged yet</source>
        <translation>尚无人确认的告警</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Acknowledge</source>
        <translation>确认</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Acknowledge selected alarms</source>
        <translation>确认所选告警</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Acknowledge the selected alarms (kept by the machine service)</source>
        <translation>确认所选告警（由设备服务记录）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Acknowledge all</source>
        <translation>全部确认</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Acknowledge all alarms</source>
        <translation>确认全部告警</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Acknowledge every alarm raised so far</source>
        <translation>确认迄今产生的全部告警</translation>
    </message>
    <message>
        <location line="+3" />
        <source>acknowledge all alarms</source>
        <translation>确认全部告警</translation>
    </message>
    <message>
        <location line="+14" />
        <location line="+2" />
        <source>Event log</source>
        <translation>事件日志</translation>
    </message>
    <message>
        <location line="-1" />
        <source>Kind</source>
        <translation>类别</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Event</source>
        <translation>事件</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Commands with their replies, alarms and state changes, kept across restarts</source>
        <translation>指令及其应答、告警和状态变化，重启后仍保留</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Event log file</source>
        <translation>事件日志文件</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Where the event log is kept</source>
        <translation>事件日志的保存位置</translation>
    </message>
    <message>
        <location line="+8" />
        <location line="+1" />
        <source>Simulation</source>
        <translation>仿真</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The simulated plant's wind and the simulators' faults (simulation only)</source>
        <translation>仿真对象的风载与仿真器故障（仅限仿真）</translation>
    </message>
    <message>
        <location line="+4" />
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Wind mean speed</source>
        <translation>平均风速</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Mean wind speed at the cabin</source>
        <translation>馈源舱处的平均风速</translation>
    </message>
    <message>
        <location line="+1" />
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Wind direction</source>
        <translation>风向</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Azimuth from global X towards Y the wind blows towards</source>
        <translation>风的去向方位角，由全局 X 轴向 Y 轴量取</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Wind gusts</source>
        <translation>阵风</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Turbulence intensity: the gusts' standard deviation over the mean speed</source>
        <translation>湍流强度：阵风标准差与平均风速之比</translation>
    </message>
    <message>
        <location line="+1" />
        <location line="+1" />
        <source>Set wind</source>
        <translation>设置风</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Give the plant this wind now</source>
        <translation>立即对仿真对象施加此风</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Wind now</source>
        <translation>当前风况</translation>
    </message>
    <message>
        <location line="+0" />
        <source>The plant's wind now (mean and gusts)</source>
        <translation>仿真对象当前的风（平均与阵风）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Wind speed</source>
        <translation>风速</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Direction</source>
        <translation>风向</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Gusts</source>
        <translation>阵风</translation>
    </message>
    <message>
        <location line="+11" />
        <source>Fault device</source>
        <translation>故障设备</translation>
    </message>
    <message>
        <location line="+0" />
        <source>The simulated device to fault</source>
        <translation>要注入故障的仿真设备</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Fault mode</source>
        <translation>故障模式</translation>
    </message>
    <message>
        <location line="+0" />
        <source>What the device does wrong</source>
        <translation>设备的故障表现</translation>
    </message>
    <message>
        <location line="+2" />
        <location line="+298" />
        <source>all</source>
        <translation>全部</translation>
    </message>
    <message>
        <location line="-296" />
        <source>Fault channel</source>
        <translation>故障通道</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The winch or leg (1-6), or all; whole-device modes act on all</source>
        <translation>卷扬机或支腿（1-6），或全部；整机类模式作用于全部</translation>
    </message>
    <message>
        <location line="+1" />
        <location line="+2" />
        <location line="+15" />
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="-16" />
        <source>Fault start</source>
        <translation>故障开始</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Seconds from now</source>
        <translation>从现在起的秒数</translation>
    </message>
    <message>
        <location line="+2" />
        <location line="+296" />
        <source>until cleared</source>
        <translation>直至清除</translation>
    </message>
    <message>
        <location line="-295" />
        <source>Fault duration</source>
        <translation>故障持续时间</translation>
    </message>
    <message>
        <location line="+1" />
        <source>How long the fault acts; 0: until cleared</source>
        <translation>故障作用时长；0：直至清除</translation>
    </message>
    <message>
        <location line="+2" />
        <source>NaN / corrupt frame</source>
        <translation>NaN / 损坏帧</translation>
    </message>
    <message>
        <location line="+2" />
        <source>out of range</source>
        <translation>超出范围</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Garbage kind</source>
        <translation>无效数据类型</translation>
    </message>
    <message>
        <location line="+0" />
        <source>garbage: what the feedback holds</source>
        <translation>无效数据：反馈中的内容</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Fault bias</source>
        <translation>故障偏置</translation>
    </message>
    <message>
        <location line="+1" />
        <source>wrong: offset in encoder counts (drives, legs) or metres (tracker)</source>
        <translation>错误：偏置，单位为编码器计数（驱动、支腿）或米（跟踪仪）</translation>
    </message>
    <message>
        <location line="+1" />
        <source> /s</source>
        <translation> /s</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Fault drift</source>
        <translation>故障漂移</translation>
    </message>
    <message>
        <location line="+0" />
        <source>wrong: offset added per second</source>
        <translation>错误：每秒增加的偏置</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Fault delay</source>
        <translation>故障延迟</translation>
    </message>
    <message>
        <location line="+0" />
        <source>delayed: extra delay, up to 1 s</source>
        <translation>延迟：额外延迟，最多 1 s</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Fault drop fraction</source>
        <translation>故障丢失比例</translation>
    </message>
    <message>
        <location line="+1" />
        <source>intermittent: the fraction of calls or samples lost</source>
        <translation>间歇：丢失的调用或样本所占比例</translation>
    </message>
    <message>
        <location line="+1" />
        <source> N</source>
        <translation> N</translation>
    </message>
    <message>
        <location line="+1" />
        <source>2 × overload limit</source>
        <translation>2 × 过载限值</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Fault force</source>
        <translation>故障附加力</translation>
    </message>
    <message>
        <location line="+0" />
        <source>leg overload: force added</source>
        <translation>支腿过载：附加的力</translation>
    </message>
    <message>
        <location line="+1" />
        <location line="+1" />
        <source>Inject fault</source>
        <translation>注入故障</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Inject this fault now</source>
        <translation>立即注入此故障</translation>
    </message>
    <message>
        <location line="+1" />
        <location line="+17" />
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <location line="-16" />
        <location line="+16" />
        <source>Mode</source>
        <translation>模式</translation>
    </message>
    <message>
        <location line="-15" />
        <location line="+15" />
        <source>Channel</source>
        <translation>通道</translation>
    </message>
    <message>
        <location line="-14" />
        <source>Start after</source>
        <translation>延时开始</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Garbage</source>
        <translation>无效数据</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Bias</source>
        <translation>偏置</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Drift</source>
        <translation>漂移</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Delay</source>
        <translation>延迟</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Drop fraction</source>
        <translation>丢失比例</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Force</source>
        <translation>力</translation>
    </message>
    <message>
        <location line="+7" />
        <source>Id</source>
        <translation>ID</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Start (s)</source>
        <translation>开始（s）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Duration (s)</source>
        <translation>时长（s）</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Now</source>
        <translation>当前</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Simulator faults</source>
        <translation>仿真器故障</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Faults acting now or scheduled, on the simulated devices</source>
        <translation>仿真设备上正在作用或已计划的故障</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Clear</source>
        <translation>清除</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Clear selected fault</source>
        <translation>清除所选故障</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Clear the selected fault</source>
        <translation>清除所选故障</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Clear all</source>
        <translation>全部清除</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Clear all faults</source>
        <translation>清除全部故障</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Clear every simulator fault</source>
        <translation>清除全部仿真器故障</translation>
    </message>
    <message>
        <location line="+3" />
        <source>clear all simulator faults</source>
        <translation>清除全部仿真器故障</translation>
    </message>
    <message>
        <location line="+64" />
        <source>all channels</source>
        <translation>全部通道</translation>
    </message>
    <message>
        <location line="+1" />
        <source>channel %1</source>
        <translation>通道 %1</translation>
    </message>
    <message>
        <location line="+3" />
        <source>inject fault: %1, %2, %3</source>
        <translation>注入故障：%1，%2，%3</translation>
    </message>
    <message>
        <location line="+10" />
        <source>clear simulator fault %1</source>
        <translation>清除仿真器故障 %1</translation>
    </message>
    <message>
        <location line="+9" />
        <source>set wind: %1 m/s towards %2°, gusts %3</source>
        <translation>设置风：%1 m/s，吹向 %2°，阵风 %3</translation>
    </message>
    <message>
        <location line="+13" />
        <source>acknowledge alarm %1</source>
        <translation>确认告警 %1</translation>
    </message>
    <message>
        <location line="+18" />
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <location line="+11" />
        <source>— (no plan)</source>
        <translation>—（无规划）</translation>
    </message>
    <message>
        <location line="+4" />
        <source>on</source>
        <translation>开</translation>
    </message>
    <message>
        <location line="+0" />
        <source>off</source>
        <translation>关</translation>
    </message>
    <message>
        <location line="+2" />
        <source>fault 0x%1</source>
        <translation>故障 0x%1</translation>
    </message>
    <message>
        <location line="+0" />
        <source>ok</source>
        <translation>正常</translation>
    </message>
    <message>
        <location line="+2" />
        <source>moving</source>
        <translation>运动中</translation>
    </message>
    <message>
        <location line="+0" />
        <source>still</source>
        <translation>静止</translation>
    </message>
    <message>
        <location line="+6" />
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <location line="+3" />
        <source>0x%1</source>
        <translation>0x%1</translation>
    </message>
    <message>
        <location line="+0" />
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <location line="+3" />
        <source>not answering</source>
        <translation>无应答</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%1 Hz (configured %2 Hz)</source>
        <translation>%1 Hz（配置 %2 Hz）</translation>
    </message>
    <message>
        <location line="+3" />
        <source>%1 ms (age %2 ms)</source>
        <translation>%1 ms（距今 %2 ms）</translation>
    </message>
    <message>
        <location line="+3" />
        <source>%1 ms (nominal %2 ms)</source>
        <translation>%1 ms（标称 %2 ms）</translation>
    </message>
    <message>
        <location line="+3" />
        <source>p99 %1 ms, max %2 ms</source>
        <translation>p99 %1 ms，最大 %2 ms</translation>
    </message>
    <message>
        <location line="+3" />
        <source>%1 of %2 cycles</source>
        <translation>%1 / %2 个周期</translation>
    </message>
    <message>
        <location line="+1" />
        <source>p99 %1 µs, max %2 µs</source>
        <translation>p99 %1 µs，最大 %2 µs</translation>
    </message>
    <message>
        <location line="+4" />
        <source>%1° (point %2)</source>
        <translation>%1°（点 %2）</translation>
    </message>
    <message>
        <location line="+1" />
        <source>no plan</source>
        <translation>无规划</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%1 N (%2 … %3 N)</source>
        <translation>%1 N（%2 … %3 N）</translation>
    </message>
    <message>
        <location line="+6" />
        <source>%1 ms%2</source>
        <translation>%1 ms%2</translation>
    </message>
    <message>
        <location line="+2" />
        <source> (global search)</source>
        <translation>（全局搜索）</translation>
    </message>
    <message>
        <location line="+3" />
        <source>%1 waits, %2 s in all, longest %3 s%4</source>
        <translation>%1 次等待，共 %2 s，最长 %3 s%4</translation>
    </message>
    <message>
        <location line="+4" />
        <source>; waiting %1 s</source>
        <translation>；正在等待 %1 s</translation>
    </message>
    <message>
        <location line="+14" />
        <source>present</source>
        <translation>存在</translation>
    </message>
    <message>
        <location line="+0" />
        <source>gone</source>
        <translation>已消失</translation>
    </message>
    <message>
        <location line="+1" />
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <location line="+0" />
        <source>no</source>
        <translation>否</translation>
    </message>
    <message numerus="yes">
        <location line="+15" />
        <source>%n unacknowledged</source>
        <translation>
            <numerusform>%n 条未确认</numerusform>
        </translation>
    </message>
    <message>
        <location line="+14" />
        <source>now %1 m/s (mean %2 m/s)</source>
        <translation>当前 %1 m/s（平均 %2 m/s）</translation>
    </message>
    <message>
        <location line="+16" />
        <source>acting</source>
        <translation>作用中</translation>
    </message>
    <message>
        <location line="+0" />
        <source>scheduled</source>
        <translation>已计划</translation>
    </message>
</context>
<context>
    <name>m3::ui::StopButton</name>
    <message>
        <location filename="../console/StopButton.cpp" line="+11" />
        <source>STOP</source>
        <translation>停止</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Emergency stop</source>
        <translation>急停</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Emergency stop: drives off, brakes on (F1, from anywhere)</source>
        <translation>急停：驱动器断电，制动器抱闸（F1，任何位置均可）</translation>
    </message>
</context>
<context>
    <name>m3::ui::VisibilityPlot</name>
    <message>
        <location filename="../observations/VisibilityPlot.cpp" line="+14" />
        <source>Visibility plot</source>
        <translation>可见性图</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Elevation of the selected source against UTC; the dashed line is the zenith-angle limit, shaded spans are too close to the Sun, green bars the windows it may be observed in, the vertical line now</source>
        <translation>所选源仰角随 UTC 的变化；虚线为天顶角限制，阴影区距太阳过近，绿条为可观测时间窗，竖线为当前时刻</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Select a source to see its visibility</source>
        <translation>选中一个源以查看其可见性</translation>
    </message>
    <message>
        <location line="+7" />
        <source>%1: %2 windows, zenith-angle limit %3 deg</source>
        <translation>%1：%2 个时间窗，天顶角限制 %3°</translation>
    </message>
    <message>
        <location line="+81" />
        <source>zenith-angle limit %1°</source>
        <translation>天顶角限制 %1°</translation>
    </message>
    <message>
        <location line="+18" />
        <source>now</source>
        <translation>当前</translation>
    </message>
</context>
</TS>