<?xml version='1.0' encoding='utf-8'?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>QObject</name>
    <message>
        <location filename="../../app/console/Console.cpp" line="+40" />
        <source>Configuration %1 (%2). Devices: simulated (seed %3). Queue and event log in %4.
Keys: F1 e-stop from anywhere; Ctrl+R reset; Ctrl+E enable; Ctrl+D disable; Ctrl+H hold; Ctrl+U resume; Alt+1… pages; Ctrl+1…3 camera presets.</source>
        <translation>配置 %1（%2）。设备：仿真（种子 %3）。观测队列和事件日志位于 %4。
按键：F1 任何位置急停；Ctrl+R 复位；Ctrl+E 使能；Ctrl+D 去使能；Ctrl+H 保持；Ctrl+U 继续；Alt+1… 切换页面；Ctrl+1…3 相机视角。</translation>
    </message>
    <message>
        <location line="+7" />
        <source>Settings</source>
        <translation>设置</translation>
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
        <location filename="../console/MainWindow.cpp" line="+24" />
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
        <location line="+11" />
        <source>%1 (Alt+%2)</source>
        <translation>%1（Alt+%2）</translation>
    </message>
    <message>
        <location line="+28" />
        <source>all devices simulated; simulated UTC %1</source>
        <translation>全部设备为仿真；仿真 UTC %1</translation>
    </message>
    <message>
        <location line="+7" />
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
    <name>m3::ui::OperatePage</name>
    <message>
        <location filename="../console/OperatePage.cpp" line="+27" />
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
        <location line="+1" />
        <source>Camera preset %1 (%2). Right-drag orbits, left-drag pans, the wheel zooms</source>
        <translation>相机视角 %1（%2）。右键拖动旋转，左键拖动平移，滚轮缩放</translation>
    </message>
    <message>
        <location line="+11" />
        <source>Cabin and feed readout</source>
        <translation>馈源舱与馈源读数</translation>
    </message>
    <message>
        <location line="+34" />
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
        <location line="+5" />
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
        <location filename="../console/SimulationBanner.cpp" line="+10" />
        <source>Simulation mode</source>
        <translation>仿真模式</translation>
    </message>
    <message>
        <location line="+6" />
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
        <location line="+9" />
        <source>UTC —  LST —</source>
        <translation>UTC —  恒星时 —</translation>
    </message>
    <message>
        <location line="+4" />
        <source>UTC %1   LST %2</source>
        <translation>UTC %1   恒星时 %2</translation>
    </message>
</context>
<context>
    <name>m3::ui::StateStrip</name>
    <message>
        <location filename="../console/StateStrip.cpp" line="+100" />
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
        <location line="+1" />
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
</TS>