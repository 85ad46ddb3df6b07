<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>FitRunner</name>
    <message>
        <source>No demonstrations were found (%1). Mark them on the timeline (right-click, Add Demonstration Here, then drag its edges) or type their frames in the Demonstrations panel.</source>
        <translation>未找到演示（%1）。请在时间轴上标记（右键“在此添加演示”，再拖动其边缘），或在“演示”面板中输入其帧。</translation>
    </message>
</context>
<context>
    <name>Robot</name>
    <message>
        <source>UR5 arm</source>
        <translation>UR5 机械臂</translation>
    </message>
    <message>
        <source>iCub left arm</source>
        <translation>iCub 左臂</translation>
    </message>
    <message>
        <source>iCub left arm and torso</source>
        <translation>iCub 左臂与躯干</translation>
    </message>
</context>
<context>
    <name>Undo</name>
    <message>
        <source>Change Thresholds</source>
        <translation>更改阈值</translation>
    </message>
    <message>
        <source>Choose Frames</source>
        <translation>选择坐标系</translation>
    </message>
    <message>
        <source>There is no such constraint</source>
        <translation>没有这个约束</translation>
    </message>
    <message>
        <source>Edit %1</source>
        <translation>编辑%1</translation>
    </message>
</context>
<context>
    <name>nss::gui::CandidatePlot</name>
    <message>
        <source>No fit yet</source>
        <translation>尚未拟合</translation>
    </message>
    <message>
        <source>chosen</source>
        <translation>已选</translation>
    </message>
    <message>
        <source>accepted, not the simplest</source>
        <translation>可接受，但不是最简单的</translation>
    </message>
    <message>
        <source>explains too few poses</source>
        <translation>解释的位姿太少</translation>
    </message>
    <message>
        <source>%1, %2 DoF: %3 of the poses explained (%4)</source>
        <translation>%1，%2 自由度：解释了 %3 的位姿（%4）</translation>
    </message>
    <message numerus="yes">
        <source>DoF of %n candidate(s)</source>
        <translation>
            <numerusform>%n 个候选的自由度</numerusform>
        </translation>
    </message>
    <message>
        <source>required: %1</source>
        <translation>要求：%1</translation>
    </message>
</context>
<context>
    <name>nss::gui::ConstraintPanel</name>
    <message>
        <source>Redundant: %1</source>
        <translation>冗余：%1</translation>
    </message>
    <message numerus="yes">
        <source>Nullspace: %1, %n DoF</source>
        <translation>
            <numerusform>零空间：%1，%n 自由度</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nss::gui::ConstraintTableModel</name>
    <message>
        <source>Constraint</source>
        <translation>约束</translation>
    </message>
    <message>
        <source>Constrained</source>
        <translation>受约束</translation>
    </message>
    <message>
        <source>Fixed</source>
        <translation>固定</translation>
    </message>
    <message>
        <source>Min</source>
        <translation>最小</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>最大</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>, opposite</source>
        <translation>，反向</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>毫米</translation>
    </message>
    <message>
        <source>Not a number: %1</source>
        <translation>不是数字：%1</translation>
    </message>
    <message>
        <source>mm/turn</source>
        <translation>毫米/圈</translation>
    </message>
    <message>
        <source>A screw: the turn and the advance along the axis are coupled by the lead.</source>
        <translation>螺旋：转动与沿轴的前进由导程耦合。</translation>
    </message>
    <message>
        <source>The range is a share of the height of %1/%2 (%3 mm): it scales with a taller or shorter object.</source>
        <translation>该范围是 %1/%2 高度（%3 毫米）的比例：随更高或更矮的物体缩放。</translation>
    </message>
    <message>
        <source>A screw needs a lead other than 0 mm per turn</source>
        <translation>螺旋需要不为每圈 0 毫米的导程</translation>
    </message>
    <message>
        <source> (derived from the fit: no geometry of the object matched it)</source>
        <translation>（由拟合推导：物体没有与之匹配的几何）</translation>
    </message>
    <message>
        <source>Geometries of %1, the constrained body</source>
        <translation>%1（受约束刚体）的几何</translation>
    </message>
    <message>
        <source>Geometries of %1, the fixed body</source>
        <translation>%1（固定刚体）的几何</translation>
    </message>
</context>
<context>
    <name>nss::gui::DemonstrationsPanel</name>
    <message>
        <source>Take</source>
        <translation>录制</translation>
    </message>
    <message>
        <source>First frame</source>
        <translation>起始帧</translation>
    </message>
    <message>
        <source>Last frame</source>
        <translation>结束帧</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>长度</translation>
    </message>
    <message>
        <source>Type a frame number to move a demonstration&apos;s edge</source>
        <translation>输入帧号以移动演示的边缘</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>添加</translation>
    </message>
    <message>
        <source>Add a demonstration of one second at the playhead</source>
        <translation>在播放头处添加一段一秒的演示</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Detect</source>
        <translation>检测</translation>
    </message>
    <message>
        <source>Find the demonstrations in the takes (holds, or the stretch a low-DoF model explains)</source>
        <translation>在录制中查找演示（停留，或低自由度模型能解释的片段）</translation>
    </message>
    <message>
        <source>e.g. 120-190, 420-488, 2:35-97</source>
        <translation>例如 120-190, 420-488, 2:35-97</translation>
    </message>
    <message>
        <source>Frame ranges as the command line&apos;s --frames takes them (2:A-B for the second take); Enter replaces the demonstrations</source>
        <translation>与命令行 --frames 相同的帧范围（第二个录制用 2:A-B）；按回车替换演示</translation>
    </message>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <source>Detection: the shortest hold that counts as a demonstration</source>
        <translation>检测：可算作演示的最短停留</translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation>帧：</translation>
    </message>
    <message>
        <source>Shortest hold:</source>
        <translation>最短停留：</translation>
    </message>
    <message>
        <source>%1 frames</source>
        <translation>%1 帧</translation>
    </message>
    <message>
        <source>Detected: %1</source>
        <translation>已检测：%1</translation>
    </message>
    <message>
        <source>There is no take %1 (the project has %2).</source>
        <translation>没有录制 %1（项目共有 %2 个）。</translation>
    </message>
    <message>
        <source>The first frame (%1) comes after the last (%2).</source>
        <translation>起始帧（%1）在结束帧（%2）之后。</translation>
    </message>
    <message>
        <source>Frames %1-%2 are not all in take %3 (frames %4-%5).</source>
        <translation>帧 %1-%2 不全在录制 %3 中（帧 %4-%5）。</translation>
    </message>
    <message>
        <source>Not frame ranges: %1</source>
        <translation>不是帧范围：%1</translation>
    </message>
    <message>
        <source>Type Demonstrations</source>
        <translation>输入演示</translation>
    </message>
    <message>
        <source>Add Demonstration</source>
        <translation>添加演示</translation>
    </message>
    <message>
        <source>Remove Demonstration</source>
        <translation>删除演示</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a frame number.</source>
        <translation>“%1”不是帧号。</translation>
    </message>
    <message>
        <source>Edit Demonstration</source>
        <translation>编辑演示</translation>
    </message>
    <message>
        <source>First</source>
        <translation>起始</translation>
    </message>
    <message>
        <source>Last</source>
        <translation>结束</translation>
    </message>
    <message>
        <source>Sure</source>
        <translation>置信</translation>
    </message>
    <message>
        <source>Confidence of the detection (0-1)</source>
        <translation>检测置信度（0-1）</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>Why left out</source>
        <translation>未采用原因</translation>
    </message>
    <message>
        <source>Holds the detection did not take as demonstrations; double-click one to take it in</source>
        <translation>检测未作为演示采用的停留；双击可将其纳入</translation>
    </message>
    <message>
        <source>Take In</source>
        <translation>纳入</translation>
    </message>
    <message>
        <source>Make the selected holds demonstrations</source>
        <translation>将所选停留设为演示</translation>
    </message>
    <message>
        <source>Left out: none</source>
        <translation>未采用：无</translation>
    </message>
    <message numerus="yes">
        <source>Left out: %n hold(s)</source>
        <translation>
            <numerusform>未采用：%n 次停留</numerusform>
        </translation>
    </message>
    <message>
        <source>Take In Hold</source>
        <translation>纳入停留</translation>
    </message>
    <message>
        <source>Take In Holds</source>
        <translation>纳入多个停留</translation>
    </message>
    <message>
        <source>taken out by hand</source>
        <translation>手动移除</translation>
    </message>
</context>
<context>
    <name>nss::gui::FitPanel</name>
    <message>
        <source> mm</source>
        <translation> 毫米</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Fixed frame</source>
        <translation>固定坐标系</translation>
    </message>
    <message>
        <source>Constrained frame</source>
        <translation>受约束坐标系</translation>
    </message>
    <message>
        <source>Position error</source>
        <translation>位置误差</translation>
    </message>
    <message>
        <source>Rotation error</source>
        <translation>旋转误差</translation>
    </message>
    <message>
        <source>Explained poses</source>
        <translation>已解释位姿</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>拟合</translation>
    </message>
    <message>
        <source>Fit every candidate model to the relative poses and choose one (Ctrl+F)</source>
        <translation>将所有候选模型拟合到相对位姿并选择一个 (Ctrl+F)</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <source>DoF</source>
        <translation>自由度</translation>
    </message>
    <message>
        <source>Explained</source>
        <translation>已解释</translation>
    </message>
    <message>
        <source>RMS mm</source>
        <translation>均方根 毫米</translation>
    </message>
    <message>
        <source>RMS °</source>
        <translation>均方根 °</translation>
    </message>
    <message>
        <source>Skill loaded from a file: fit again to see the candidates.</source>
        <translation>技能从文件加载：重新拟合以查看候选模型。</translation>
    </message>
    <message>
        <source>No model explains enough poses: raise the error limits or lower the explained share.</source>
        <translation>没有模型能解释足够的位姿：请提高误差限值或降低解释比例。</translation>
    </message>
    <message>
        <source>%1 (%2 DoF): %3 of %4 poses within the limits</source>
        <translation>%1（%2 自由度）：%4 个位姿中 %3 在限值内</translation>
    </message>
</context>
<context>
    <name>nss::gui::MainWindow</name>
    <message>
        <source>Play or pause the take (Space)</source>
        <translation>播放或暂停录制（空格）</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>拟合</translation>
    </message>
    <message>
        <source>Constraints</source>
        <translation>约束</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Selected %1</source>
        <translation>已选择 %1</translation>
    </message>
    <message>
        <source>The fit failed: %1</source>
        <translation>拟合失败：%1</translation>
    </message>
    <message>
        <source>Fit cancelled</source>
        <translation>拟合已取消</translation>
    </message>
    <message>
        <source>Open a Motive take (File ▸ Open, or drop it here) to begin</source>
        <translation>打开一个 Motive 录制以开始（文件 ▸ 打开，或拖放到此处）</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;New Project</source>
        <translation>新建项目(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Save Project</source>
        <translation>保存项目(&amp;S)</translation>
    </message>
    <message>
        <source>Save Project &amp;As…</source>
        <translation>项目另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>首选项(&amp;P)…</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Skill</source>
        <translation>技能(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Fit</source>
        <translation>拟合(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Detect Demonstrations</source>
        <translation>检测演示(&amp;D)</translation>
    </message>
    <message>
        <source>Detect Demonstrations</source>
        <translation>检测演示</translation>
    </message>
    <message>
        <source>&amp;Play</source>
        <translation>播放(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About Nullspace Studio</source>
        <translation>关于 Nullspace Studio(&amp;A)</translation>
    </message>
    <message>
        <source>About Nullspace Studio</source>
        <translation>关于 Nullspace Studio</translation>
    </message>
    <message>
        <source>&lt;b&gt;Nullspace Studio %1&lt;/b&gt;&lt;p&gt;Learn robot skills from human demonstrations as geometric nullspaces.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Nullspace Studio %1&lt;/b&gt;&lt;p&gt;将人类演示学习为几何零空间形式的机器人技能。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>%1[*] — Nullspace Studio</source>
        <translation>%1[*] — Nullspace Studio</translation>
    </message>
    <message>
        <source>Nullspace Studio</source>
        <translation>Nullspace Studio</translation>
    </message>
    <message>
        <source>Open Skill</source>
        <translation>打开技能</translation>
    </message>
    <message>
        <source>%1: not a take (.csv), object library or skill (.json), or project (.nssproj)</source>
        <translation>%1：不是录制 (.csv)、物体库或技能 (.json)，也不是项目 (.nssproj)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>已打开 %1</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>打开</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <source>Projects (*.nssproj)</source>
        <translation>项目 (*.nssproj)</translation>
    </message>
    <message>
        <source>There is no skill to export yet: fit one first.</source>
        <translation>尚无可导出的技能：请先拟合。</translation>
    </message>
    <message>
        <source>Skills (*.json)</source>
        <translation>技能 (*.json)</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>已导出 %1</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them?</source>
        <translation>项目有未保存的更改。是否保存？</translation>
    </message>
    <message>
        <source>Open a take first.</source>
        <translation>请先打开一个录制。</translation>
    </message>
    <message>
        <source>Choose the fixed and constrained frames first (%1).</source>
        <translation>请先选择固定和受约束坐标系（%1）。</translation>
    </message>
    <message>
        <source>Fitting…</source>
        <translation>正在拟合…</translation>
    </message>
    <message>
        <source>Fit Skill</source>
        <translation>拟合技能</translation>
    </message>
    <message>
        <source>Fitted %1 (%2 DoF) to %3 poses</source>
        <translation>已将 %1（%2 自由度）拟合到 %3 个位姿</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>自动保存失败：%1</translation>
    </message>
    <message>
        <source>Recover work</source>
        <translation>恢复工作</translation>
    </message>
    <message>
        <source>Nullspace Studio did not close properly last time. Recover the autosaved project?</source>
        <translation>Nullspace Studio 上次未正常关闭。是否恢复自动保存的项目？</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>机器人</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>正在读取 %1…</translation>
    </message>
    <message>
        <source>Loading cancelled</source>
        <translation>已取消加载</translation>
    </message>
    <message>
        <source>Opened %1; not restored: %2</source>
        <translation>已打开 %1；未能恢复：%2</translation>
    </message>
    <message>
        <source>%1 (and %2 more: see the Robot panel)</source>
        <translation>%1（另有 %2 条：见机器人面板）</translation>
    </message>
    <message>
        <source>Demonstrations</source>
        <translation>演示</translation>
    </message>
    <message>
        <source>Rigid Body from Markers</source>
        <translation>由标记点构成刚体</translation>
    </message>
    <message>
        <source>Name of the rigid body:</source>
        <translation>刚体名称：</translation>
    </message>
    <message>
        <source>Nullspace Studio files (*.nssproj *.csv *.c3d *.json);;Projects (*.nssproj);;Takes (*.csv *.c3d);;Object libraries and skills (*.json);;All files (*)</source>
        <translation>Nullspace Studio 文件 (*.nssproj *.csv *.c3d *.json);;项目 (*.nssproj);;录制 (*.csv *.c3d);;物体库与技能 (*.json);;所有文件 (*)</translation>
    </message>
    <message numerus="yes">
        <source>Rigid body %1 built from %n marker(s), saved in %2</source>
        <translation>
            <numerusform>刚体 %1 由 %n 个标记点构成，已保存到 %2</numerusform>
        </translation>
    </message>
    <message>
        <source>Open Take</source>
        <translation>打开录制</translation>
    </message>
    <message>
        <source>%1 is a second take. Add it to this project (the fit pools the demonstrations of both), or open it alone in a new project?</source>
        <translation>%1 是第二个录制。添加到此项目（拟合将合并两者的演示），还是在新项目中单独打开？</translation>
    </message>
    <message>
        <source>Add to Project</source>
        <translation>添加到项目</translation>
    </message>
    <message>
        <source>Open Alone</source>
        <translation>单独打开</translation>
    </message>
    <message>
        <source>Reset &amp;Layout</source>
        <translation>重置布局(&amp;L)</translation>
    </message>
    <message>
        <source>The docks are back where they start</source>
        <translation>各面板已恢复到初始位置</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>导出(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Skill (SKILL.json)…</source>
        <translation>技能(SKILL.json)(&amp;S)…</translation>
    </message>
    <message>
        <source>&amp;URDF Joints…</source>
        <translation>URDF 关节(&amp;U)…</translation>
    </message>
    <message>
        <source>&amp;Task Space Region (TSR)…</source>
        <translation>任务空间区域 (TSR)(&amp;T)…</translation>
    </message>
    <message>
        <source>&amp;MoveIt Constraints…</source>
        <translation>MoveIt 约束(&amp;M)…</translation>
    </message>
    <message>
        <source>URDF (*.urdf)</source>
        <translation>URDF (*.urdf)</translation>
    </message>
    <message>
        <source>Task Space Regions (*.json)</source>
        <translation>任务空间区域 (*.json)</translation>
    </message>
    <message>
        <source>MoveIt constraints (*.yaml)</source>
        <translation>MoveIt 约束 (*.yaml)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>1 joint, exact</source>
        <translation>1 个关节，精确</translation>
    </message>
    <message>
        <source>%1 joints, exact</source>
        <translation>%1 个关节，精确</translation>
    </message>
    <message>
        <source>exact</source>
        <translation>精确</translation>
    </message>
    <message>
        <source>an outer approximation: its poses lie within %1 mm and %2° of the skill</source>
        <translation>外逼近：其位姿与技能相差不超过 %1 mm 和 %2°</translation>
    </message>
    <message>
        <source>Exported %1 (%2)</source>
        <translation>已导出 %1（%2）</translation>
    </message>
    <message>
        <source>&amp;Show</source>
        <translation>显示(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Floor</source>
        <translation>地面(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Trails</source>
        <translation>轨迹(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Bodies and Objects</source>
        <translation>刚体与物体(&amp;B)</translation>
    </message>
    <message>
        <source>&amp;Labels</source>
        <translation>标签(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Nullspace</source>
        <translation>零空间(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Demonstrated and Sampled Poses</source>
        <translation>示教与采样位姿(&amp;D)</translation>
    </message>
    <message>
        <source>Constraint &amp;Handles</source>
        <translation>约束手柄(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>机器人(&amp;R)</translation>
    </message>
    <message numerus="yes">
        <source>Marker %1: %n marker(s) selected (Shift+click adds one; three or more make a rigid body: Edit ▸ Make Rigid Body from Markers)</source>
        <translation>
            <numerusform>标记 %1：已选择 %n 个标记（Shift+单击可添加；三个或更多可组成刚体：编辑 ▸ 由标记创建刚体）</numerusform>
        </translation>
    </message>
    <message>
        <source>Make Rigid &amp;Body from Markers…</source>
        <translation>由标记创建刚体(&amp;B)…</translation>
    </message>
    <message>
        <source>Select three or more markers in the 3D view (Shift+click) or the Takes panel</source>
        <translation>在三维视图（Shift+单击）或“录制与物体”面板中选择三个或更多标记</translation>
    </message>
    <message>
        <source>Takes</source>
        <translation>录制</translation>
    </message>
    <message>
        <source>Nullspace Studio did not close properly last time. Recover the unsaved changes to %1?</source>
        <translation>Nullspace Studio 上次未正常关闭。恢复对 %1 的未保存更改吗？</translation>
    </message>
    <message>
        <source>Recovered the unsaved project</source>
        <translation>已恢复未保存的项目</translation>
    </message>
    <message>
        <source>Recovered the unsaved changes to %1</source>
        <translation>已恢复对 %1 的未保存更改</translation>
    </message>
    <message>
        <source>&amp;Home: Frame Everything</source>
        <translation>主视图：显示全部(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;Look at Hand and Object</source>
        <translation>查看手和物体(&amp;L)</translation>
    </message>
    <message>
        <source>Re-fit</source>
        <translation>重新拟合</translation>
    </message>
    <message>
        <source>The new fit has no place for your edits of:
%1

Replace them with the fit&apos;s constraints, or keep the skill as you edited it?</source>
        <translation>新的拟合无法保留您对以下内容的编辑：
%1

用拟合的约束替换，还是保留您编辑后的技能？</translation>
    </message>
    <message>
        <source>Replace</source>
        <translation>替换</translation>
    </message>
    <message>
        <source>Keep My Edits</source>
        <translation>保留我的编辑</translation>
    </message>
    <message>
        <source>The fit was for an earlier state of the project and was dropped: fit again.</source>
        <translation>该拟合针对项目的较早状态，已被丢弃：请重新拟合。</translation>
    </message>
    <message numerus="yes">
        <source>Kept the skill as edited: the new fit has no place for %n edit(s).</source>
        <translation>
            <numerusform>已保留编辑后的技能：新的拟合无法保留 %n 处编辑。</numerusform>
        </translation>
    </message>
    <message>
        <source>Change Thresholds</source>
        <translation>更改阈值</translation>
    </message>
    <message numerus="yes">
        <source>; %n edited constraint(s) kept</source>
        <translation>
            <numerusform>；保留了 %n 个编辑过的约束</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>; %n edit(s) replaced by the fit</source>
        <translation>
            <numerusform>；%n 处编辑被拟合替换</numerusform>
        </translation>
    </message>
    <message>
        <source>Save the Object Library</source>
        <translation>保存物体库</translation>
    </message>
    <message>
        <source>Object libraries (*.json)</source>
        <translation>物体库 (*.json)</translation>
    </message>
    <message>
        <source>Choose where to save the object library for %1 first.</source>
        <translation>请先选择 %1 的物体库保存位置。</translation>
    </message>
    <message>
        <source>&amp;Reach Map</source>
        <translation>可达图(&amp;R)</translation>
    </message>
    <message>
        <source>Colour the nullspace by what the robot shown reaches, judged again after every edit</source>
        <translation>按所示机器人能否到达为零空间着色，每次编辑后重新判断</translation>
    </message>
    <message>
        <source>Cannot compare with %1: %2</source>
        <translation>无法与 %1 比较：%2</translation>
    </message>
    <message>
        <source>Comparing %1 with %2: the same skill and obstacles, one camera</source>
        <translation>正在比较 %1 与 %2：相同的技能和障碍物，同一相机</translation>
    </message>
    <message>
        <source>%1: reaches %2 of the skill&apos;s %3 poses</source>
        <translation>%1：可到达技能 %3 个位姿中的 %2</translation>
    </message>
    <message>
        <source>Suggest Placement needs a skill and a robot beside its object</source>
        <translation>建议摆放需要一个技能和位于其物体旁的机器人</translation>
    </message>
    <message>
        <source>Searching for where the robot reaches the skill best…</source>
        <translation>正在搜索机器人最能完成该技能的位置…</translation>
    </message>
    <message>
        <source>Suggest Placement could not search: the robot changed</source>
        <translation>建议摆放无法搜索：机器人已更改</translation>
    </message>
    <message>
        <source>Suggest Placement: the robot moved while searching; search again</source>
        <translation>建议摆放：搜索期间机器人被移动；请重新搜索</translation>
    </message>
    <message>
        <source>The robot already stands where it reaches the skill best (%1 of the poses)</source>
        <translation>机器人已位于最能完成该技能的位置（%1 的位姿）</translation>
    </message>
    <message>
        <source>Suggested Placement</source>
        <translation>建议的摆放</translation>
    </message>
    <message>
        <source>Robot moved to where it reaches %1 of the skill&apos;s poses (%2 placements tried; Undo puts it back). Or leave the robot and move the object by %3 mm, %4 mm in the robot&apos;s x, y and turn it by %5°</source>
        <translation>机器人已移至可到达技能 %1 位姿的位置（尝试了 %2 种摆放；撤销可复原）。或保持机器人不动，将物体沿机器人的 x、y 移动 %3 毫米、%4 毫米并旋转 %5°</translation>
    </message>
</context>
<context>
    <name>nss::gui::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>首选项</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>系统语言</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <source>The language changes when Nullspace Studio starts again.</source>
        <translation>语言将在 Nullspace Studio 下次启动时更改。</translation>
    </message>
</context>
<context>
    <name>nss::gui::ReachLegend</name>
    <message>
        <source>Reach map colours</source>
        <translation>可达图颜色</translation>
    </message>
    <message>
        <source>reached</source>
        <translation>可到达</translation>
    </message>
    <message>
        <source>out of reach</source>
        <translation>超出范围</translation>
    </message>
    <message>
        <source>joint limits</source>
        <translation>关节限位</translation>
    </message>
    <message>
        <source>collision</source>
        <translation>碰撞</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>%1 of %2 poses judged</source>
        <translation>已判断 %2 个位姿中的 %1 个</translation>
    </message>
    <message>
        <source>%1 poses</source>
        <translation>%1 个位姿</translation>
    </message>
    <message>
        <source>Reach map (%1, %2): %3</source>
        <translation>可达图（%1，%2）：%3</translation>
    </message>
    <message>
        <source>Reach: %1 of %2 poses judged</source>
        <translation>可达：已判断 %2 个位姿中的 %1 个</translation>
    </message>
    <message>
        <source>Reach: %1 poses</source>
        <translation>可达：%1 个位姿</translation>
    </message>
</context>
<context>
    <name>nss::gui::ResidualLegend</name>
    <message>
        <source>Residual colours</source>
        <translation>残差颜色</translation>
    </message>
    <message>
        <source>Demonstrated poses: green on the nullspace, red at %1 mm / %2° from it or more</source>
        <translation>演示位姿：绿色在零空间上，红色表示偏离 %1 mm / %2° 或更多</translation>
    </message>
    <message>
        <source>on the set</source>
        <translation>在集合上</translation>
    </message>
    <message>
        <source>%1 mm / %2°</source>
        <translation>%1 mm / %2°</translation>
    </message>
</context>
<context>
    <name>nss::gui::RobotComparison</name>
    <message>
        <source>The second robot&apos;s view</source>
        <translation>第二个机器人的视图</translation>
    </message>
    <message>
        <source>%1: judging the reach…</source>
        <translation>%1：正在判断可达性…</translation>
    </message>
    <message>
        <source>%1: reaches %2 of the skill&apos;s %3 poses</source>
        <translation>%1：可到达技能 %3 个位姿中的 %2</translation>
    </message>
</context>
<context>
    <name>nss::gui::RobotPanel</name>
    <message>
        <source>No robot</source>
        <translation>无机器人</translation>
    </message>
    <message>
        <source>Place Beside Object</source>
        <translation>放置在物体旁</translation>
    </message>
    <message>
        <source>Put the robot where the skill&apos;s fixed object stands in its workspace</source>
        <translation>放置机器人，使技能的固定物体位于其工作空间内</translation>
    </message>
    <message>
        <source>Sample and Solve</source>
        <translation>采样并求解</translation>
    </message>
    <message>
        <source>Sample poses from the skill where the fixed object is now and solve each for the robot</source>
        <translation>在固定物体当前位置从技能中采样位姿，并为机器人逐一求解</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>机器人</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>位姿数</translation>
    </message>
    <message>
        <source>Solving…</source>
        <translation>正在求解…</translation>
    </message>
    <message>
        <source>Choose a robot to preview the skill on it.</source>
        <translation>选择一个机器人以预览技能。</translation>
    </message>
    <message>
        <source>Fit a skill whose fixed body is tracked at this frame to solve it.</source>
        <translation>请拟合一个固定刚体在此帧被跟踪的技能以进行求解。</translation>
    </message>
    <message>
        <source>Ready: sample and solve the skill&apos;s poses.</source>
        <translation>就绪：采样并求解技能的位姿。</translation>
    </message>
    <message>
        <source>solved</source>
        <translation>已求解</translation>
    </message>
    <message>
        <source>not solved: %1</source>
        <translation>未求解：%1</translation>
    </message>
    <message>
        <source>Open Task…</source>
        <translation>打开任务…</translation>
    </message>
    <message>
        <source>Open a task sequence (the tea making: skills in order on a robot) and play its steps</source>
        <translation>打开任务序列（泡茶：机器人上按顺序执行的技能）并逐步播放</translation>
    </message>
    <message>
        <source>Open Task</source>
        <translation>打开任务</translation>
    </message>
    <message>
        <source>Task sequences (*.json)</source>
        <translation>任务序列 (*.json)</translation>
    </message>
    <message>
        <source>Solving the task&apos;s %1 steps…</source>
        <translation>正在求解任务的 %1 个步骤…</translation>
    </message>
    <message>
        <source>Task: %1 of %2 steps solved. Step %3, %4: %5</source>
        <translation>任务：已求解 %2 个步骤中的 %1 个。第 %3 步，%4：%5</translation>
    </message>
    <message>
        <source>Load URDF…</source>
        <translation>加载 URDF…</translation>
    </message>
    <message>
        <source>Load URDF</source>
        <translation>加载 URDF</translation>
    </message>
    <message>
        <source>Robot descriptions (*.urdf)</source>
        <translation>机器人描述 (*.urdf)</translation>
    </message>
    <message>
        <source>Add Obstacle</source>
        <translation>添加障碍物</translation>
    </message>
    <message>
        <source>Put a box between the robot and the object; drag it in the 3D view and the pose re-solves around it inside the skill&apos;s nullspace</source>
        <translation>在机器人和物体之间放一个箱子；在三维视图中拖动它，位姿会在技能的零空间内绕开它重新求解</translation>
    </message>
    <message>
        <source>Remove Obstacles</source>
        <translation>移除障碍物</translation>
    </message>
    <message>
        <source>Drag the obstacle in the 3D view: the pose re-solves around it</source>
        <translation>在三维视图中拖动障碍物：位姿会绕开它重新求解</translation>
    </message>
    <message>
        <source>the robot preview (view.robot): %1</source>
        <translation>机器人预览 (view.robot)：%1</translation>
    </message>
    <message>
        <source>The meshes of package %1 were not found (not under ROS_PACKAGE_PATH, AMENT_PREFIX_PATH or the URDF&apos;s folders). Choose the folder that holds the package?</source>
        <translation>未找到软件包 %1 的网格（不在 ROS_PACKAGE_PATH、AMENT_PREFIX_PATH 或 URDF 所在的文件夹中）。要选择包含该软件包的文件夹吗？</translation>
    </message>
    <message>
        <source>Folder holding package %1</source>
        <translation>包含软件包 %1 的文件夹</translation>
    </message>
    <message>
        <source>Not loaded as described:</source>
        <translation>未能按描述加载：</translation>
    </message>
    <message>
        <source> (%1 by the nullspace search)</source>
        <translation>（其中 %1 个由零空间搜索求得）</translation>
    </message>
    <message>
        <source>Solved %1 of %2%3. Pose %4: %5</source>
        <translation>已求解 %1/%2%3。位姿 %4：%5</translation>
    </message>
    <message>
        <source>solved by the nullspace search</source>
        <translation>由零空间搜索求解</translation>
    </message>
    <message>
        <source>Task %1: %2</source>
        <translation>任务 %1：%2</translation>
    </message>
    <message>
        <source>The link the tool is on (the hand): names like a tool or a hand come first</source>
        <translation>工具所在的连杆（手）：名称像工具或手的排在前面</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>横滚</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>俯仰</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>偏航</translation>
    </message>
    <message>
        <source>Tool offset along the tip link&apos;s %1 axis, in mm</source>
        <translation>沿末端连杆 %1 轴的工具偏移（毫米）</translation>
    </message>
    <message>
        <source>Tool turn: %1 in degrees (about the tip link&apos;s %2 axis, applied in URDF&apos;s roll-pitch-yaw order)</source>
        <translation>工具旋转：%1（度，绕末端连杆的 %2 轴，按 URDF 的横滚-俯仰-偏航顺序）</translation>
    </message>
    <message>
        <source>Tool link</source>
        <translation>工具连杆</translation>
    </message>
    <message>
        <source>Offset (mm)</source>
        <translation>偏移（毫米）</translation>
    </message>
    <message>
        <source>Turn (°)</source>
        <translation>旋转（°）</translation>
    </message>
    <message>
        <source>Tool on %1: solve again to see the skill with it.</source>
        <translation>工具位于 %1：重新求解以查看使用它的技能。</translation>
    </message>
    <message>
        <source>Tip link (the hand; its offset and turn are set in the panel):</source>
        <translation>末端连杆（手；其偏移和旋转在面板中设置）：</translation>
    </message>
    <message>
        <source>Suggest Placement</source>
        <translation>建议摆放</translation>
    </message>
    <message>
        <source>Move the robot to where it reaches the most of the skill&apos;s poses around the object (searched over 60 × 60 cm and every heading; Undo puts it back)</source>
        <translation>将机器人移至能到达物体周围最多技能位姿的位置（在 60 × 60 厘米及所有朝向中搜索；撤销可复原）</translation>
    </message>
    <message>
        <source>Show a second robot beside this one, in a second view with the same camera, each with its reach map</source>
        <translation>在旁边的第二个视图中以同一相机显示第二个机器人，各自带有可达图</translation>
    </message>
    <message>
        <source>Reach</source>
        <translation>可达</translation>
    </message>
    <message>
        <source>Compare with</source>
        <translation>比较对象</translation>
    </message>
    <message>
        <source>No comparison</source>
        <translation>不比较</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>%1 of %2 poses judged so far</source>
        <translation>目前已判断 %2 个位姿中的 %1 个</translation>
    </message>
    <message>
        <source>%1 poses</source>
        <translation>%1 个位姿</translation>
    </message>
    <message>
        <source>Reach: %1 of %2</source>
        <translation>可达：%2 中的 %1</translation>
    </message>
    <message>
        <source>Most of the poses not reached: %1</source>
        <translation>多数未到达位姿的原因：%1</translation>
    </message>
</context>
<context>
    <name>nss::gui::TakesPanel</name>
    <message>
        <source>Item</source>
        <translation>项目</translation>
    </message>
    <message>
        <source>Tracked</source>
        <translation>跟踪率</translation>
    </message>
    <message>
        <source>%1 frames, %2 Hz</source>
        <translation>%1 帧，%2 Hz</translation>
    </message>
    <message numerus="yes">
        <source>%n marker(s)</source>
        <translation>
            <numerusform>%n 个标记点</numerusform>
        </translation>
    </message>
    <message>
        <source>objects</source>
        <translation>物体</translation>
    </message>
    <message>
        <source>  (built from markers)</source>
        <translation>  （由标记点构成）</translation>
    </message>
    <message>
        <source>  (built from markers, in place of the file&apos;s)</source>
        <translation>  （由标记点构成，替代文件中的）</translation>
    </message>
    <message numerus="yes">
        <source>Make a Rigid Body of %n Marker(s)…</source>
        <translation>
            <numerusform>由 %n 个标记点构成刚体…</numerusform>
        </translation>
    </message>
    <message>
        <source>Select three or more markers (Ctrl+click)</source>
        <translation>选择三个或更多标记点（Ctrl+单击）</translation>
    </message>
</context>
<context>
    <name>nss::gui::TimelineWidget</name>
    <message>
        <source>Open a take to see its timeline</source>
        <translation>打开录制以查看其时间轴</translation>
    </message>
    <message numerus="yes">
        <source>frame %1 · %2 s · %n demonstration(s)</source>
        <translation>
            <numerusform>第 %1 帧 · %2 秒 · %n 个演示</numerusform>
        </translation>
    </message>
    <message>
        <source>Adjust Demonstration</source>
        <translation>调整演示</translation>
    </message>
    <message>
        <source>Add Demonstration</source>
        <translation>添加演示</translation>
    </message>
    <message>
        <source>Remove Demonstration</source>
        <translation>删除演示</translation>
    </message>
    <message>
        <source>Add Demonstration Here</source>
        <translation>在此添加演示</translation>
    </message>
    <message>
        <source>demonstration %1: frames %2-%3 (%4 s)</source>
        <translation>演示 %1：帧 %2-%3（%4 秒）</translation>
    </message>
    <message>
        <source>Click or drag to scrub (arrows, Page Up/Down, Home/End step); drag a demonstration&apos;s edge to adjust it; right-click to add or remove one</source>
        <translation>单击或拖动以定位（方向键、Page Up/Down、Home/End 跳转）；拖动演示的边缘以调整；右键添加或删除</translation>
    </message>
    <message>
        <source>%1, as short as a hold may be (%2 s)</source>
        <translation>%1，已是停留允许的最短时长（%2 秒）</translation>
    </message>
</context>
<context>
    <name>nss::gui::ViewDrag</name>
    <message>
        <source>The hand follows inside the skill&apos;s nullspace</source>
        <translation>手在技能的零空间内跟随</translation>
    </message>
    <message>
        <source>Cannot follow: %1</source>
        <translation>无法跟随：%1</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>毫米</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>已拒绝：%1</translation>
    </message>
    <message>
        <source>The pose re-solves around %1 inside the skill&apos;s nullspace</source>
        <translation>位姿在技能的零空间内绕开%1重新求解</translation>
    </message>
    <message>
        <source>Blocked: %1</source>
        <translation>受阻：%1</translation>
    </message>
    <message>
        <source>lower end</source>
        <translation>下端</translation>
    </message>
    <message>
        <source>upper end</source>
        <translation>上端</translation>
    </message>
    <message>
        <source>value</source>
        <translation>值</translation>
    </message>
    <message>
        <source>%1, %2: %3 (drag to change)</source>
        <translation>%1，%2：%3（拖动以修改）</translation>
    </message>
    <message>
        <source>%1 (drag over the floor: the pose re-solves around it)</source>
        <translation>%1（在地面上拖动：位姿会绕开它重新求解）</translation>
    </message>
    <message>
        <source>%1 (click to select)</source>
        <translation>%1（点击选择）</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Marker %1</source>
        <translation>标记点 %1</translation>
    </message>
</context>
</TS>
