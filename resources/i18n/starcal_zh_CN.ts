<?xml version='1.0' encoding='utf-8'?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>Budget</name>
    <message>
        <source>catalogue position of the stars</source>
        <translation>恒星的星表位置</translation>
    </message>
    <message>
        <source>time offset star minus IMU</source>
        <translation>星时间减 IMU 时间的偏差</translation>
    </message>
    <message>
        <source>time reference (UTC of the data)</source>
        <translation>时间基准(数据的 UTC)</translation>
    </message>
    <message>
        <source>clock fits of the time tags</source>
        <translation>时间标签的时钟拟合</translation>
    </message>
    <message>
        <source>star time rounded to the IMU sample</source>
        <translation>星时间取整到 IMU 采样</translation>
    </message>
    <message>
        <source>refraction model</source>
        <translation>折射模型</translation>
    </message>
    <message>
        <source>star sensor calibration (plate scale)</source>
        <translation>星敏感器标定(像面比例)</translation>
    </message>
    <message>
        <source>site latitude</source>
        <translation>站点纬度</translation>
    </message>
    <message>
        <source>site longitude</source>
        <translation>站点经度</translation>
    </message>
    <message>
        <source>site height</source>
        <translation>站点高度</translation>
    </message>
    <message>
        <source>local gravity</source>
        <translation>当地重力</translation>
    </message>
    <message>
        <source>held by the filter</source>
        <translation>由滤波器处理</translation>
    </message>
    <message>
        <source>not applicable</source>
        <translation>不适用</translation>
    </message>
    <message>
        <source>central difference</source>
        <translation>中心差分</translation>
    </message>
</context>
<context>
    <name>Lessons</name>
    <message>
        <source>Which turn makes which state observable</source>
        <translation>哪种转动使哪个状态可观</translation>
    </message>
    <message>
        <source>Hold only</source>
        <translation>仅静止</translation>
    </message>
    <message>
        <source>One turn about the boresight</source>
        <translation>绕视轴转动一次</translation>
    </message>
    <message>
        <source>One turn about another axis</source>
        <translation>绕另一轴转动一次</translation>
    </message>
    <message>
        <source>Two axes</source>
        <translation>两个转轴</translation>
    </message>
    <message>
        <source>From the paper's plan to a designed one</source>
        <translation>从论文的计划到设计的计划</translation>
    </message>
    <message>
        <source>The paper plan</source>
        <translation>论文的计划</translation>
    </message>
    <message>
        <source>The paper's plan (Table 1, group 1) turns 90° in heading, then rolls +45° and back, in 1000 s: α ends near 0.7″, 0.2″ and 1.3″, the reference for the next steps.</source>
        <translation>论文的计划(表 1,第 1 组)在 1000 秒内先航向转动 90°,再横滚 +45° 并转回:α 最终约为 0.7″、0.2″ 和 1.3″,作为后续步骤的参照。</translation>
    </message>
    <message>
        <source>A narrow field</source>
        <translation>窄视场</translation>
    </message>
    <message>
        <source>The designed plan</source>
        <translation>设计的计划</translation>
    </message>
    <message>
        <source>The plan optimizer (Run &gt; Design plan) asked for 3″ on every α finds a plan of about 100 s that meets it, ten times shorter than the paper's.</source>
        <translation>要求每个 α 达到 3″ 时,计划优化器(运行 &gt; 设计计划)找到一个约 100 秒、满足要求的计划,比论文的计划短十倍。</translation>
    </message>
    <message>
        <source>Held still, the star sensor sees only the sum of the installation error α and the attitude error φ: nothing tells αz from the heading error φU, and αz ends near 140″ after 1000 s.</source>
        <translation>保持静止时,星敏感器只能看到安装误差 α 与姿态误差 φ 之和:没有任何量能把 αz 与航向误差 φU 区分开,1000 秒后 αz 仍约为 140″。</translation>
    </message>
    <message>
        <source>A 90° heading turn about the boresight separates αx and αy from the tilt (below 1″), but a turn about the boresight cannot reveal αz: it stays near 130″.</source>
        <translation>绕视轴的 90° 航向转动把 αx、αy 与水平姿态误差分开(低于 1″),但绕视轴的转动无法揭示 αz:它仍约为 130″。</translation>
    </message>
    <message>
        <source>A 45° roll (about y, across the boresight) makes αz observable (about 1.3″), but with one axis αx stays near 3″ and the accelerometer bias ∇y near 15 µg.</source>
        <translation>45° 横滚(绕与视轴垂直的 y 轴)使 αz 可观(约 1.3″),但只有一个转轴时 αx 仍约为 3″,加速度计零偏 ∇y 仍约为 15 µg。</translation>
    </message>
    <message>
        <source>A heading turn followed by a roll makes every α observable to about 1″ or better, and ∇y falls to about 3 µg: two axes are the minimum.</source>
        <translation>先航向转动再横滚,每个 α 都可观,精度约 1″ 或更好,∇y 降至约 3 µg:两个转轴是最低要求。</translation>
    </message>
    <message>
        <source>With the same plan and a 1°×1° field the stars sit close to the boresight, so a turn about it moves them little: αz grows from about 1.3″ to about 8.5″.</source>
        <translation>同样的计划、1°×1° 的视场下恒星都靠近视轴,绕视轴的转动几乎不移动它们:αz 从约 1.3″ 增大到约 8.5″。</translation>
    </message>
</context>
<context>
    <name>PlanCheck</name>
    <message>
        <source>, </source>
        <translation>、</translation>
    </message>
    <message>
        <source>%1 is weakly observable: its uncertainty falls only by a factor %2</source>
        <translation>%1 弱可观:其不确定度仅减小为 1/%2</translation>
    </message>
    <message>
        <source>%1 and %2 move together: only their sum is seen (correlation eigenvalue %3)</source>
        <translation>%1 与 %2 一起变化:只能观测到两者之和(相关特征值 %3)</translation>
    </message>
    <message>
        <source>%1 and %2 move together: only their difference is seen (correlation eigenvalue %3)</source>
        <translation>%1 与 %2 一起变化:只能观测到两者之差(相关特征值 %3)</translation>
    </message>
    <message>
        <source>%1 move together: only a combination of them is seen (correlation eigenvalue %2)</source>
        <translation>%1 一起变化:只能观测到它们的某种组合(相关特征值 %2)</translation>
    </message>
    <message>
        <source>alpha_z ends %1 times less certain than alpha_x/alpha_y (%2 arcsec): the stars lie %3 arcsec from the boresight on average, so a turn about the boresight hardly moves them.</source>
        <translation>αz 最终的不确定度是 αx/αy 的 %1 倍(%2″):恒星平均距视轴 %3″,绕视轴转动几乎不移动它们。</translation>
    </message>
    <message>
        <source>Choose stars well off the boresight (a few tenths of the field or more), or use a wider field.</source>
        <translation>选择远离视轴的恒星(视场的十分之几或更远),或使用更大的视场。</translation>
    </message>
    <message>
        <source>The plan has no rotation</source>
        <translation>计划中没有转动</translation>
    </message>
    <message>
        <source>Every rotation turns about one axis</source>
        <translation>所有转动都绕同一个轴</translation>
    </message>
    <message>
        <source>%1: %2.</source>
        <translation>%1:%2。</translation>
    </message>
    <message>
        <source>Add a rotation about a second axis (for example roll 45 deg at 15 deg/s) after the first one.</source>
        <translation>在第一次转动之后加入绕第二个轴的转动(例如以 15°/s 横滚 45°)。</translation>
    </message>
    <message>
        <source>Only %1 distinct star(s) seen: %2.</source>
        <translation>只观测到 %1 颗不同的恒星:%2。</translation>
    </message>
    <message>
        <source>Only %1 distinct star(s) seen in the whole plan.</source>
        <translation>整个计划中只观测到 %1 颗不同的恒星。</translation>
    </message>
    <message>
        <source>Sight at least three different stars, at different attitudes.</source>
        <translation>在不同姿态下观测至少三颗不同的恒星。</translation>
    </message>
    <message>
        <source>%1 over this plan.</source>
        <translation>%1(在本计划中)。</translation>
    </message>
    <message>
        <source>Expected for gyro drift under angle random walk (see docs); a longer plan reduces it as 1/sqrt(T).</source>
        <translation>在角随机游走下陀螺漂移属正常现象(见文档);更长的计划按 1/sqrt(T) 减小它。</translation>
    </message>
    <message>
        <source>%1.</source>
        <translation>%1。</translation>
    </message>
    <message>
        <source>Lengthen the plan, or dwell at a new attitude reached by a rotation about another axis.</source>
        <translation>延长计划,或绕另一个轴转动到新姿态后停留。</translation>
    </message>
    <message>
        <source>The dwell of segment %1 (%2 s) reduces no uncertainty by even 1 %.</source>
        <translation>第 %1 段的停留(%2 s)没有使任何不确定度减小哪怕 1 %。</translation>
    </message>
    <message>
        <source>Shorten it, or move it to an attitude reached by a rotation about a new axis.</source>
        <translation>缩短它,或将其移到绕新轴转动后到达的姿态。</translation>
    </message>
    <message>
        <source>Segment %1 sweeps the boresight at %2 deg/s: a star crosses the %3 deg field in %4 s, faster than the %5 s frame period, so no star is tracked during the turn.</source>
        <translation>第 %1 段使视轴以 %2°/s 扫过天空:恒星在 %4 s 内穿过 %3° 视场,快于 %5 s 的帧周期,因此转动期间无法跟踪恒星。</translation>
    </message>
    <message>
        <source>Turn slower than %1 deg/s to keep tracking, or accept re-acquisition after the turn.</source>
        <translation>转速低于 %1°/s 以保持跟踪,或接受转动后重新捕获。</translation>
    </message>
    <message>
        <source>%1 reaches %2 %3 (1 sigma), not the requested %4.</source>
        <translation>%1 达到 %2 %3(1σ),未达到要求的 %4。</translation>
    </message>
    <message>
        <source>For a noise-limited state, about %1 s of plan would be needed (%2x longer), or better stars/sensors.</source>
        <translation>对于受噪声限制的状态,约需 %1 s 的计划(延长 %2 倍),或更好的星/传感器。</translation>
    </message>
    <message>
        <source>%1 ends with almost its initial uncertainty (degree %2).</source>
        <translation>%1 结束时几乎仍为初始不确定度(可观度 %2)。</translation>
    </message>
    <message>
        <source>See the weak directions: the plan does not excite this state.</source>
        <translation>见弱方向:该计划未激励此状态。</translation>
    </message>
    <message>
        <source>The %1 deg field holds %2 stars brighter than V %3 on average (%4 catalogue stars, %5 per square degree): most pointings see no star; %6 of %7 dwells see no star (segment %8).</source>
        <translation>%1° 视场内平均只有 %2 颗亮于 %3 等的星(星表共 %4 颗,每平方度 %5 颗):多数指向看不到星;%7 个驻留中有 %6 个看不到星(第 %8 段)。</translation>
    </message>
    <message>
        <source>The %1 deg field holds %2 stars brighter than V %3 on average (%4 catalogue stars, %5 per square degree): most pointings see no star; every dwell of the plan sees at least one star.</source>
        <translation>%1° 视场内平均只有 %2 颗亮于 %3 等的星(星表共 %4 颗,每平方度 %5 颗):多数指向看不到星;计划的每个驻留都至少能看到一颗星。</translation>
    </message>
    <message>
        <source>Use a deeper catalogue (kstars-data's stars.dat, about 126,000 stars to V 9, or stellarium-data's Hipparcos/Tycho files) with a matching magnitude limit, or point_at segments that aim the boresight at bright stars.</source>
        <translation>使用更深的星表(kstars-data 的 stars.dat,约 126,000 颗星至 9 等,或 stellarium-data 的 Hipparcos/Tycho 文件)并设相应的星等限,或用 point_at 段将视轴对准亮星。</translation>
    </message>
    <message>
        <source>alpha_z ends %1 times less certain than alpha_x/alpha_y (%2 arcsec): the stars lie %3 arcsec from the boresight on average (%4 of the half field): as far off as the %5 deg field allows, so a turn about the boresight moves them little.</source>
        <translation>αz 最终的不确定度是 αx/αy 的 %1 倍(%2″):恒星平均距视轴 %3″(半视场的 %4),已是 %5° 视场所允许的最远处,因此绕视轴转动对它们的移动很小。</translation>
    </message>
    <message>
        <source>Use a wider field: alpha_z's lever arm is the stars' offset from the boresight.</source>
        <translation>使用更大的视场:αz 的力臂就是恒星偏离视轴的距离。</translation>
    </message>
    <message>
        <source>Add rotations about two different axes (for example heading 90 deg, then roll 45 deg at 15 deg/s), each followed by a dwell.</source>
        <translation>加入绕两个不同轴的转动(例如先转航向 90°,再以 15°/s 横滚 45°),每次转动后停留一段时间。</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Attitude error φ</source>
        <translation>姿态误差 φ</translation>
    </message>
    <message>
        <source>Velocity error δV</source>
        <translation>速度误差 δV</translation>
    </message>
    <message>
        <source>Gyro drift ε</source>
        <translation>陀螺漂移 ε</translation>
    </message>
    <message>
        <source>Accelerometer bias ∇</source>
        <translation>加速度计零偏 ∇</translation>
    </message>
    <message>
        <source>Installation error α</source>
        <translation>安装误差 α</translation>
    </message>
    <message>
        <source>%1: unknown format "%2" (expected png, pdf or svg)</source>
        <translation>%1: 未知格式“%2”(应为 png、pdf 或 svg)</translation>
    </message>
    <message>
        <source>%1: could not write the file</source>
        <translation>%1: 无法写入文件</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <source>IMU rate</source>
        <translation>IMU 频率</translation>
    </message>
    <message>
        <source>Gyro bias</source>
        <translation>陀螺零偏</translation>
    </message>
    <message>
        <source>Gyro ARW</source>
        <translation>陀螺角度随机游走</translation>
    </message>
    <message>
        <source>Accelerometer bias</source>
        <translation>加速度计零偏</translation>
    </message>
    <message>
        <source>Accelerometer VRW</source>
        <translation>加速度计速度随机游走</translation>
    </message>
    <message>
        <source>Star sensor field</source>
        <translation>星敏感器视场</translation>
    </message>
    <message>
        <source>Star noise (3σ)</source>
        <translation>星敏感器噪声 (3σ)</translation>
    </message>
    <message>
        <source>Initial misalignment</source>
        <translation>初始失准角</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>轴</translation>
    </message>
    <message>
        <source>Rate [°/s]</source>
        <translation>角速度 [°/s]</translation>
    </message>
    <message>
        <source>Start [s]</source>
        <translation>开始 [s]</translation>
    </message>
    <message>
        <source>End [s]</source>
        <translation>结束 [s]</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>标签</translation>
    </message>
    <message>
        <source>, stopped</source>
        <translation>,已停止</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>估计</translation>
    </message>
    <message>
        <source>Truth</source>
        <translation>真值</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>误差</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>&lt;p&gt;Least-squares α baseline: %1 arcsec (%2 stars).&lt;/p&gt;</source>
        <translation>&lt;p&gt;最小二乘 α 基准:%1 角秒(%2 颗星)。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;No findings. Final rank %1 of 15.&lt;/p&gt;</source>
        <translation>&lt;p&gt;无问题。最终秩 %1 / 15。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Plots&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;曲线&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>%1: could not write the report</source>
        <translation>%1: 无法写入报告</translation>
    </message>
    <message>
        <source>IMU</source>
        <translation>惯性测量单元</translation>
    </message>
    <message>
        <source>Stars</source>
        <translation>星点</translation>
    </message>
    <message>
        <source>Time sync</source>
        <translation>时间同步</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Info</source>
        <translation>信息</translation>
    </message>
    <message>
        <source>type 0x%1</source>
        <translation>类型 0x%1</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>不通过</translation>
    </message>
    <message>
        <source>inconclusive</source>
        <translation>无定论</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>info</source>
        <translation>信息</translation>
    </message>
    <message>
        <source>%1 (commit %2)</source>
        <translation>%1(提交 %2)</translation>
    </message>
    <message>
        <source>not sent</source>
        <translation>未发送</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>被测量</translation>
    </message>
    <message>
        <source>Place</source>
        <translation>地点</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>未填写</translation>
    </message>
    <message>
        <source>Estimate [arcsec]</source>
        <translation>估计值 [角秒]</translation>
    </message>
    <message>
        <source>Estimate [arcmin]</source>
        <translation>估计值 [角分]</translation>
    </message>
    <message>
        <source>U (k = 2) [arcsec]</source>
        <translation>U(k = 2)[角秒]</translation>
    </message>
    <message>
        <source>Verdict:</source>
        <translation>判定:</translation>
    </message>
    <message>
        <source>&lt;p class='small'&gt;Stars used %1, rejected %2; velocity updates %3.&lt;/p&gt;</source>
        <translation>&lt;p class='small'&gt;使用星 %1,拒绝 %2;速度更新 %3。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>数据源</translation>
    </message>
    <message>
        <source>replay of a recording</source>
        <translation>记录回放</translation>
    </message>
    <message>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>SHA-256</source>
        <translation>SHA-256</translation>
    </message>
    <message>
        <source>not computed</source>
        <translation>未计算</translation>
    </message>
    <message>
        <source>live link %1</source>
        <translation>实时链路 %1</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>链路</translation>
    </message>
    <message>
        <source>no link counters</source>
        <translation>无链路计数</translation>
    </message>
    <message>
        <source>End</source>
        <translation>结束</translation>
    </message>
    <message>
        <source>unknown (real data)</source>
        <translation>未知(实测数据)</translation>
    </message>
    <message>
        <source>Software</source>
        <translation>软件</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Every state (t = %1 s)&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;全部状态(t = %1 s)&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>场景</translation>
    </message>
    <message>
        <source>Installation error α (truth)</source>
        <translation>安装误差 α(真值)</translation>
    </message>
    <message>
        <source>Figure %1</source>
        <translation>图 %1</translation>
    </message>
    <message>
        <source>Figure %1: %2</source>
        <translation>图 %1:%2</translation>
    </message>
    <message>
        <source>Star definitions</source>
        <translation>星定义</translation>
    </message>
    <message>
        <source>%1 frames; %2 CRC failures, %3 gaps, %4 lost, %5 late, %6 duplicates, %7 clock jumps</source>
        <translation>%1 帧;%2 次 CRC 错误,%3 处间断,%4 帧丢失,%5 帧迟到,%6 帧重复,%7 次时钟跳变</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不通过</translation>
    </message>
    <message>
        <source>INCONCLUSIVE</source>
        <translation>无定论</translation>
    </message>
    <message>
        <source>Verdict: %1</source>
        <translation>判定:%1</translation>
    </message>
    <message>
        <source>error</source>
        <translation>错误</translation>
    </message>
    <message>
        <source>Segment %1: </source>
        <translation>第 %1 段:</translation>
    </message>
    <message>
        <source>Star attitude</source>
        <translation>星敏姿态</translation>
    </message>
    <message>
        <source>hold</source>
        <translation>静止</translation>
    </message>
    <message>
        <source>rotate %1 %2°</source>
        <translation>绕 %1 转 %2°</translation>
    </message>
    <message>
        <source>rotate to attitude</source>
        <translation>转到姿态</translation>
    </message>
    <message>
        <source>point at %1</source>
        <translation>指向 %1</translation>
    </message>
    <message>
        <source>&lt;p class='small'&gt;Tracker attitudes used %1, rejected %2.&lt;/p&gt;</source>
        <translation>&lt;p class='small'&gt;星敏感器姿态:采用 %1,剔除 %2。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>device logs, imported into a recording</source>
        <translation>设备日志(已导入为录制文件)</translation>
    </message>
    <message>
        <source>Logs</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>DEVICE_INFO of source %1 in the recording</source>
        <translation>录制文件中源 %1 的 DEVICE_INFO</translation>
    </message>
    <message>
        <source>DEVICE_INFO of source %1 on the link</source>
        <translation>链路上源 %1 的 DEVICE_INFO</translation>
    </message>
    <message>
        <source>%1, serial %2, firmware %3 (%4)</source>
        <translation>%1,序列号 %2,固件 %3(%4)</translation>
    </message>
    <message>
        <source>0 (not set)</source>
        <translation>0(未设置)</translation>
    </message>
    <message>
        <source>&lt;b&gt;the scenario's %1.serial says %2&lt;/b&gt;</source>
        <translation>&lt;b&gt;场景的 %1.serial 为 %2&lt;/b&gt;</translation>
    </message>
    <message>
        <source>%1, serial %2 (scenario %3)</source>
        <translation>%1,序列号 %2(场景 %3)</translation>
    </message>
    <message>
        <source>model not stated</source>
        <translation>型号未说明</translation>
    </message>
    <message>
        <source>not stated</source>
        <translation>未说明</translation>
    </message>
    <message>
        <source>simulated</source>
        <translation>仿真</translation>
    </message>
    <message>
        <source>not identified (no DEVICE_INFO, no scenario %1)</source>
        <translation>未识别(无 DEVICE_INFO,场景无 %1)</translation>
    </message>
    <message>
        <source>simulated:</source>
        <translation>仿真:</translation>
    </message>
    <message>
        <source>not applicable (simulation)</source>
        <translation>不适用(仿真)</translation>
    </message>
    <message>
        <source>source %1</source>
        <translation>源 %1</translation>
    </message>
    <message>
        <source>%1: mean %2 °C (%3 to %4 °C, %5 reports)</source>
        <translation>%1:平均 %2 °C(%3 至 %4 °C,%5 次报告)</translation>
    </message>
    <message>
        <source>not reported by the device (no DEVICE_STATUS temperature)</source>
        <translation>设备未报告(DEVICE_STATUS 无温度)</translation>
    </message>
    <message>
        <source>&lt;h1&gt;Simulation report&lt;/h1&gt;&lt;p class='sim'&gt;SIMULATION: the data were simulated by StarCal. This is not a calibration certificate; it shows what the plan and the stated uncertainties give.&lt;/p&gt;</source>
        <translation>&lt;h1&gt;仿真报告&lt;/h1&gt;&lt;p class='sim'&gt;仿真:数据由 StarCal 仿真生成。本报告不是标定证书;它给出该计划及所述不确定度可达到的结果。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h1&gt;Simulation report&lt;/h1&gt;&lt;p class='sim'&gt;SIMULATION: the device marks its data as simulated (the SIMULATED flag of its frames). This is not a calibration certificate.&lt;/p&gt;</source>
        <translation>&lt;h1&gt;仿真报告&lt;/h1&gt;&lt;p class='sim'&gt;仿真:设备将其数据标记为仿真数据(帧的 SIMULATED 标志)。本报告不是标定证书。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h1&gt;Calibration certificate&lt;/h1&gt;</source>
        <translation>&lt;h1&gt;标定证书&lt;/h1&gt;</translation>
    </message>
    <message>
        <source>&lt;p class='small'&gt;StarCal: installation error of a star sensor on a strapdown inertial navigation system (SINS), with the gyro drifts and accelerometer biases of its IMU&lt;/p&gt;</source>
        <translation>&lt;p class='small'&gt;StarCal:捷联惯导系统(SINS)上星敏感器的安装误差,以及其 IMU 的陀螺漂移和加速度计零偏&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Report No.</source>
        <translation>报告编号</translation>
    </message>
    <message>
        <source>Certificate No.</source>
        <translation>证书编号</translation>
    </message>
    <message>
        <source>Date of issue</source>
        <translation>签发日期</translation>
    </message>
    <message>
        <source>&lt;h2&gt;1 Items calibrated&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;1 被标定对象&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>Star sensor</source>
        <translation>星敏感器</translation>
    </message>
    <message>
        <source>Turntable</source>
        <translation>转台</translation>
    </message>
    <message>
        <source>installation error α of the star sensor (body frame, eq. (1) of the method); gyro drifts ε and accelerometer biases ∇ of the IMU</source>
        <translation>星敏感器安装误差 α(载体系,方法中的式 (1));IMU 的陀螺漂移 ε 和加速度计零偏 ∇</translation>
    </message>
    <message>
        <source>&lt;h2&gt;2 Results&lt;/h2&gt;&lt;p&gt;No run yet.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;2 结果&lt;/h2&gt;&lt;p&gt;尚未运行。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h2&gt;2 Results (t = %1 s%2)&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;2 结果(t = %1 s%2)&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>U (k = 2), budget [arcsec]</source>
        <translation>U(k = 2,不确定度评定)[角秒]</translation>
    </message>
    <message>
        <source>filter's 2σ [arcsec]</source>
        <translation>滤波器 2σ [角秒]</translation>
    </message>
    <message>
        <source>U (k = 2)</source>
        <translation>U(k = 2)</translation>
    </message>
    <message>
        <source>&lt;td colspan='2'&gt;not calibrated by this run (σ shrank only %1-fold, at least 2-fold expected)&lt;/td&gt;</source>
        <translation>&lt;td colspan='2'&gt;本次未标定(σ 仅缩小 %1 倍,至少应缩小 2 倍)&lt;/td&gt;</translation>
    </message>
    <message>
        <source>&lt;p class='small'&gt;U is the expanded uncertainty with coverage factor k = 2 (about 95 % for a normal error), from the uncertainty budget of section 5: the filter's σ and every input it takes as exact. Each value is rounded to the last digit of its U.&lt;/p&gt;</source>
        <translation>&lt;p class='small'&gt;U 为包含因子 k = 2 的扩展不确定度(正态误差约 95 %),取自第 5 节的不确定度评定:包括滤波器的 σ 以及滤波器视为精确的每项输入。各数值均修约到其 U 的末位。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p class='small'&gt;U = 2σ of the filter's covariance (k = 2): &lt;b&gt;the uncertainty budget was not computed&lt;/b&gt; (%1), so U leaves out the inputs the filter takes as exact.&lt;/p&gt;</source>
        <translation>&lt;p class='small'&gt;U = 滤波器协方差的 2σ(k = 2):&lt;b&gt;未计算不确定度评定&lt;/b&gt;(%1),因此 U 未包含滤波器视为精确的输入。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>the session was stopped or the budget skipped</source>
        <translation>会话被停止或跳过了不确定度评定</translation>
    </message>
    <message>
        <source>on the filter's 2σ (no budget)</source>
        <translation>按滤波器 2σ(无不确定度评定)</translation>
    </message>
    <message>
        <source>guard band (ILAC-G8:09/2019 4.2.2): accepted when U ≤ %1″ − %2″ = %3″</source>
        <translation>保护带(ILAC-G8:09/2019 4.2.2):U ≤ %1″ − %2″ = %3″ 时接受</translation>
    </message>
    <message>
        <source>simple acceptance (ILAC-G8:09/2019 4.2.1, shared risk): accepted when U ≤ %1″</source>
        <translation>简单接受(ILAC-G8:09/2019 4.2.1,风险共担):U ≤ %1″ 时接受</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Decision rule: %2 (scenario verdict.decision_rule).&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;判定规则:%2(场景 verdict.decision_rule)。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h2&gt;3 Conditions&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;3 条件&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>longitude %1°, latitude %2°, height %3 m (WGS-84)</source>
        <translation>经度 %1°,纬度 %2°,高度 %3 m(WGS-84)</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>时长</translation>
    </message>
    <message>
        <source>data from %1 (scenario epoch_utc), %2 s of data</source>
        <translation>数据起于 %1(场景 epoch_utc),共 %2 s</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <source>Atmosphere (model)</source>
        <translation>大气(模型)</translation>
    </message>
    <message>
        <source>%1 hPa, %2 °C, relative humidity %3, %4 µm (refraction)</source>
        <translation>%1 hPa,%2 °C,相对湿度 %3,%4 µm(折射)</translation>
    </message>
    <message>
        <source>no refraction modelled (sky.pressure_hpa 0)</source>
        <translation>未建模折射(sky.pressure_hpa 0)</translation>
    </message>
    <message>
        <source>&lt;h2&gt;4 Method&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;4 方法&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;Kalman-filter calibration on a static base after Xu Zhihao et al., "SINS/CNS fast calibration method based on global observability analysis", Infrared and Laser Engineering, 2022: the SINS attitude and velocity errors, the gyro drifts, the accelerometer biases and the installation error α (15 states) are estimated from the star vectors of the star sensor and zero-velocity references while the table holds and turns through the plan (%1 segments, %2 s; the plan is in appendix A). StarCal's departures from the paper (docs/algorithm.md): the sign of M1 follows eq. (1) (the printed one converges to −α); the star innovation has two components in the plane normal to the star and the update is relinearised and iterated; the star references are the observed places of the catalogue (ERFA, IAU 2006/2000A) instead of the paper's eq. (6); %3; %4.&lt;/p&gt;</source>
        <translation>&lt;p&gt;静基座卡尔曼滤波标定,依据徐志浩等《全局可观测性分析的 SINS/CNS 快速标定方法》(红外与激光工程,2022):在转台按计划静止与转动期间(%1 段,%2 s;计划见附录 A),由星敏感器的星矢量和零速参考估计 SINS 姿态与速度误差、陀螺漂移、加速度计零偏和安装误差 α(15 个状态)。StarCal 与论文的差异(docs/algorithm.md):M1 的符号依式 (1)(论文印刷的符号收敛到 −α);星新息取星方向法平面内的两个分量,更新为重线性化迭代;星参考方向为星表的观测位置(ERFA,IAU 2006/2000A),而非论文式 (6);%3;%4。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>the initial attitude is the paper's φ0</source>
        <translation>初始姿态为论文的 φ0</translation>
    </message>
    <message>
        <source>the initial attitude comes from a coarse alignment of the data</source>
        <translation>初始姿态来自数据的粗对准</translation>
    </message>
    <message>
        <source>a 16th state estimates the time offset between the star sensor and the IMU</source>
        <translation>第 16 个状态估计星敏感器与 IMU 之间的时间偏差</translation>
    </message>
    <message>
        <source>the time offset between the star sensor and the IMU is not estimated (it is a term of the budget)</source>
        <translation>未估计星敏感器与 IMU 之间的时间偏差(它是不确定度评定中的一项)</translation>
    </message>
    <message>
        <source>&lt;h2&gt;5 Uncertainty budget (standard uncertainties, arcsec)&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;5 不确定度评定(标准不确定度,角秒)&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Not computed&lt;/b&gt;: %1.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;未计算&lt;/b&gt;:%1。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>the session was stopped, or the budget was not asked for</source>
        <translation>会话被停止,或未要求不确定度评定</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>分量</translation>
    </message>
    <message>
        <source>u</source>
        <translation>u</translation>
    </message>
    <message>
        <source>Source of u, notes</source>
        <translation>u 的来源与说明</translation>
    </message>
    <message>
        <source>filter (its σ)</source>
        <translation>滤波器(其 σ)</translation>
    </message>
    <message>
        <source>the run's covariance, scaled by √NEES where the Monte Carlo check found it too small</source>
        <translation>本次运行的协方差,蒙特卡洛检验发现偏小之处按 √NEES 放大</translation>
    </message>
    <message>
        <source>the run's covariance</source>
        <translation>本次运行的协方差</translation>
    </message>
    <message>
        <source> (nonlinear)</source>
        <translation>(非线性)</translation>
    </message>
    <message>
        <source>&lt;b&gt;combined u&lt;sub&gt;c&lt;/sub&gt;&lt;/b&gt;</source>
        <translation>&lt;b&gt;合成 u&lt;sub&gt;c&lt;/sub&gt;&lt;/b&gt;</translation>
    </message>
    <message>
        <source>root sum of squares</source>
        <translation>方和根</translation>
    </message>
    <message>
        <source>&lt;b&gt;U (k = 2)&lt;/b&gt;</source>
        <translation>&lt;b&gt;U(k = 2)&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;p class='small'&gt;Sensitivities: each input off by −u and +u on the receiver side of a noise-free twin of this run (its plan, site, epoch, star sensor, tuning and alignment; stars: %1), the filter run again to t = %2 s; a term's contribution is half the difference of the two final estimates (a central difference). Random inputs (catalogue positions, the rounding of star times) by random draws. Uncorrelated terms, combined as the root sum of squares (GUM).&lt;/p&gt;</source>
        <translation>&lt;p class='small'&gt;灵敏度:在本次运行的无噪声孪生仿真(相同的计划、站点、历元、星敏感器、滤波参数和对准方式;星:%1)的接收端,将每项输入分别偏移 −u 和 +u,滤波器重新运行至 t = %2 s;该分量的贡献为两次最终估计之差的一半(中心差分)。随机输入(星表位置、星时间的取整)按随机抽样。各分量不相关,按方和根合成(GUM)。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;Check of the filter's σ for this plan: %1 Monte Carlo runs, NEES %2 %3, %4 %5, %6 %7 (1 when σ is right; band [%8, %9] for the nine calibrated states together): &lt;b&gt;%10&lt;/b&gt;.&lt;/p&gt;</source>
        <translation>&lt;p&gt;本计划下滤波器 σ 的检验:%1 次蒙特卡洛运行,NEES %2 %3,%4 %5,%6 %7(σ 正确时为 1;九个标定状态共同的区间 [%8, %9]):&lt;b&gt;%10&lt;/b&gt;。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>consistent</source>
        <translation>一致</translation>
    </message>
    <message>
        <source>σ too small for some states (scaled above)</source>
        <translation>部分状态的 σ 偏小(已在上表放大)</translation>
    </message>
    <message>
        <source>&lt;h2&gt;6 Traceability&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;6 溯源性&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>catalogue: %1 (%2 stars; file %3)</source>
        <translation>星表:%1(%2 颗星;文件 %3)</translation>
    </message>
    <message>
        <source>synthetic stars of the simulation (exact directions)</source>
        <translation>仿真的合成星(方向精确)</translation>
    </message>
    <message>
        <source>Star references</source>
        <translation>星参考</translation>
    </message>
    <message>
        <source>; tracker vectors %1 (device.star_vectors)</source>
        <translation>;星敏感器矢量为 %1(device.star_vectors)</translation>
    </message>
    <message>
        <source>Astrometry</source>
        <translation>天体测量</translation>
    </message>
    <message>
        <source>ERFA %1 (IAU SOFA algorithms)</source>
        <translation>ERFA %1(IAU SOFA 算法)</translation>
    </message>
    <message>
        <source>Earth orientation</source>
        <translation>地球定向</translation>
    </message>
    <message>
        <source>IERS file %1</source>
        <translation>IERS 文件 %1</translation>
    </message>
    <message>
        <source>UT1 − UTC %1 s, polar motion %2″, %3″ (stated, no IERS file)</source>
        <translation>UT1 − UTC %1 s,极移 %2″、%3″(给定值,无 IERS 文件)</translation>
    </message>
    <message>
        <source>simulation time (exact)</source>
        <translation>仿真时间(精确)</translation>
    </message>
    <message>
        <source>no TIME_SYNC: star and IMU times taken as one clock</source>
        <translation>无 TIME_SYNC:星时间与 IMU 时间视为同一时钟</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>source %1: %2, not fitted</source>
        <translation>源 %1:%2,未拟合</translation>
    </message>
    <message>
        <source>source %1: %2, fit of %3 pairs, rms residual %4 µs%5</source>
        <translation>源 %1:%2,%3 对拟合,残差均方根 %4 µs%5</translation>
    </message>
    <message>
        <source>, stated accuracy %1 µs</source>
        <translation>,标称精度 %1 µs</translation>
    </message>
    <message>
        <source>TIME_SYNC to TAI (%1): %2</source>
        <translation>TIME_SYNC 至 TAI(%1):%2</translation>
    </message>
    <message>
        <source>Time source</source>
        <translation>时间源</translation>
    </message>
    <message>
        <source>&lt;h2&gt;7 Data&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;7 数据&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>simulation, seed %1 (settings in appendix C)</source>
        <translation>仿真,种子 %1(设置见附录 C)</translation>
    </message>
    <message>
        <source>sent by the device (errors in appendix B)</source>
        <translation>由设备发送(误差见附录 B)</translation>
    </message>
    <message>
        <source>StarCal %1, Qt %2, ERFA %3</source>
        <translation>StarCal %1,Qt %2,ERFA %3</translation>
    </message>
    <message>
        <source>&lt;h2&gt;8 Signatures&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;8 签名&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>Performed by: %1</source>
        <translation>执行人:%1</translation>
    </message>
    <message>
        <source>Approved by:</source>
        <translation>批准人:</translation>
    </message>
    <message>
        <source>signature and date</source>
        <translation>签名与日期</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Appendix A: plan checks and plan&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;附录 A:计划检查与计划&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;No observability analysis: %1.&lt;/p&gt;</source>
        <translation>&lt;p&gt;无可观测性分析:%1。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>none was computed</source>
        <translation>未计算</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Appendix B: navigation errors φ and δV&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;附录 B:导航误差 φ 与 δV&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Appendix C: simulation settings&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;附录 C:仿真设置&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>Simulation report No. %1</source>
        <translation>仿真报告编号 %1</translation>
    </message>
    <message>
        <source>Calibration certificate No. %1</source>
        <translation>标定证书编号 %1</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>第 %1 页,共 %2 页</translation>
    </message>
    <message>
        <source>SIMULATION</source>
        <translation>仿真</translation>
    </message>
    <message>
        <source>StarCal simulation report %1</source>
        <translation>StarCal 仿真报告 %1</translation>
    </message>
    <message>
        <source>StarCal calibration certificate %1</source>
        <translation>StarCal 标定证书 %1</translation>
    </message>
    <message>
        <source>, guard band %1″: U ≤ %2″</source>
        <translation>,保护带 %1″:U ≤ %2″</translation>
    </message>
    <message>
        <source>Tolerance U ≤ %1″ (k = 2%2): met</source>
        <translation>容差 U ≤ %1″(k = 2%2):满足</translation>
    </message>
    <message>
        <source>Tolerance U ≤ %1″ (k = 2%2): not met (%3)</source>
        <translation>容差 U ≤ %1″(k = 2%2):未满足(%3)</translation>
    </message>
    <message>
        <source>Not calibrated by this run: %1: σ shrank less than %2-fold (%3)</source>
        <translation>本次未标定:%1:σ 缩小不足 %2 倍(%3)</translation>
    </message>
    <message>
        <source>Next step: %1</source>
        <translation>下一步:%1</translation>
    </message>
    <message>
        <source>state</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>no turn beats holding now (worst %1 σ/σ0 %2): extend the holds or the plan</source>
        <translation>目前任何转动都不优于保持静止(最差 %1 σ/σ0 %2):请延长静止段或计划</translation>
    </message>
    <message>
        <source>turn about %1 by %2° at %3°/s, then hold %4 s: worst %5 σ/σ0 %6 → %7</source>
        <translation>绕 %1 以 %3°/s 转动 %2°,然后静止 %4 s:最差 %5 σ/σ0 %6 → %7</translation>
    </message>
</context>
<context>
    <name>SessionController</name>
    <message>
        <source>choose a recording (.scr) to replay</source>
        <translation>请选择要回放的记录 (.scr)</translation>
    </message>
    <message>
        <source>the recording %1 does not exist</source>
        <translation>记录 %1 不存在</translation>
    </message>
    <message>
        <source>the recording %1 cannot be read</source>
        <translation>无法读取记录 %1</translation>
    </message>
    <message>
        <source>a TCP client needs the device's port (1..65535); port 0 only makes sense for a listener</source>
        <translation>TCP 客户端需要设备端口 (1..65535);端口 0 仅用于监听</translation>
    </message>
    <message>
        <source>the idle timeout must be 0 (never) or a positive number of seconds</source>
        <translation>空闲超时必须为 0(从不)或正的秒数</translation>
    </message>
    <message>
        <source>the recording file %1 exists already (a recording never overwrites a file)</source>
        <translation>记录文件 %1 已存在(记录不会覆盖文件)</translation>
    </message>
</context>
<context>
    <name>Verdict</name>
    <message>
        <source>No star used</source>
        <translation>未使用任何星</translation>
    </message>
    <message>
        <source>Too few stars used</source>
        <translation>使用的星太少</translation>
    </message>
    <message>
        <source>Stars rejected</source>
        <translation>有星被拒绝</translation>
    </message>
    <message>
        <source>Innovations too large (NIS)</source>
        <translation>新息过大(NIS)</translation>
    </message>
    <message>
        <source>Innovations too small (NIS): sigmas pessimistic</source>
        <translation>新息过小(NIS):σ 偏保守</translation>
    </message>
    <message>
        <source>Innovations consistent (NIS)</source>
        <translation>新息一致(NIS)</translation>
    </message>
    <message>
        <source>NIS not tested</source>
        <translation>未检验 NIS</translation>
    </message>
    <message>
        <source>Long run of rejected stars</source>
        <translation>连续拒绝星过长</translation>
    </message>
    <message>
        <source>Sigma target not reached</source>
        <translation>未达到 σ 目标</translation>
    </message>
    <message>
        <source>Sigma targets reached</source>
        <translation>已达到 σ 目标</translation>
    </message>
    <message>
        <source>Installation error not determined</source>
        <translation>安装误差未确定</translation>
    </message>
    <message>
        <source>Weakly observable states</source>
        <translation>弱可观状态</translation>
    </message>
    <message>
        <source>Every calibrated state observable</source>
        <translation>全部标定状态可观</translation>
    </message>
    <message>
        <source>Observability not checked</source>
        <translation>未检查可观性</translation>
    </message>
    <message>
        <source>Clock fit residual high</source>
        <translation>时钟拟合残差大</translation>
    </message>
    <message>
        <source>Run stopped</source>
        <translation>运行已停止</translation>
    </message>
    <message>
        <source>Plan incomplete</source>
        <translation>计划未完成</translation>
    </message>
    <message>
        <source>Tolerance not met</source>
        <translation>未满足容差</translation>
    </message>
    <message>
        <source>Tolerance met</source>
        <translation>满足容差</translation>
    </message>
    <message>
        <source>: </source>
        <translation>:</translation>
    </message>
    <message>
        <source>the run was stopped before its end</source>
        <translation>运行在结束前被停止</translation>
    </message>
    <message>
        <source>the run was stopped before its end (%1)</source>
        <translation>运行在结束前被停止(%1)</translation>
    </message>
    <message>
        <source>the data end at %1 s, the plan at %2 s</source>
        <translation>数据在 %1 s 结束,计划在 %2 s 结束</translation>
    </message>
    <message>
        <source>no star update was made: nothing calibrated alpha</source>
        <translation>没有进行任何星更新:α 未被标定</translation>
    </message>
    <message>
        <source>all %1 star updates were rejected by the innovation gate</source>
        <translation>全部 %1 次星更新都被新息门限拒绝</translation>
    </message>
    <message>
        <source>%1 % of the star updates rejected (%2 of %3): fewer than %4 % used</source>
        <translation>%1 % 的星更新被拒绝(%3 次中 %2 次):使用率低于 %4 %</translation>
    </message>
    <message>
        <source>%1 % of the star updates rejected (%2 of %3)</source>
        <translation>%1 % 的星更新被拒绝(%3 次中 %2 次)</translation>
    </message>
    <message>
        <source>%1 accepted star updates after the first %2 star frames: too few for a NIS test (at least %3)</source>
        <translation>前 %2 帧星图之后仅接受了 %1 次星更新:不足以进行 NIS 检验(至少需要 %3 次)</translation>
    </message>
    <message>
        <source>NIS mean %1 per degree of freedom over %2 accepted star updates, %3 % interval [%4, %5]</source>
        <translation>%2 次被接受的星更新的 NIS 均值为每自由度 %1,%3 % 区间 [%4, %5]</translation>
    </message>
    <message>
        <source> (chi-square truncated at the gate %1)</source>
        <translation>(卡方分布在门限 %1 处截断)</translation>
    </message>
    <message>
        <source>; the %1 updates of the first %2 star frames left out (filter start-up)</source>
        <translation>;前 %2 帧星图的 %1 次更新未计入(滤波器启动阶段)</translation>
    </message>
    <message>
        <source>: the innovations are larger than the filter expects (R or Q too small, or a model error)</source>
        <translation>:新息大于滤波器的预期(R 或 Q 过小,或模型有误)</translation>
    </message>
    <message>
        <source>: the innovations are smaller than the filter expects (R too large or covariance inflated: the sigmas are pessimistic)</source>
        <translation>:新息小于滤波器的预期(R 过大或协方差膨胀:σ 偏保守)</translation>
    </message>
    <message>
        <source>%1 consecutive star updates rejected over %2 star frames from t = %3 s (limit %4 frames)</source>
        <translation>自 t = %3 s 起连续 %1 次星更新被拒绝,跨 %2 帧星图(限值 %4 帧)</translation>
    </message>
    <message>
        <source>final sigma above the target: %1</source>
        <translation>最终 σ 高于目标:%1</translation>
    </message>
    <message>
        <source>every requested sigma target was reached</source>
        <translation>所有要求的 σ 目标均已达到</translation>
    </message>
    <message>
        <source>no initial sigma: the shrinking of the sigmas was not checked</source>
        <translation>无初始 σ:未检查 σ 的缩小</translation>
    </message>
    <message>
        <source>sigma shrank less than %1-fold from its initial value: %2</source>
        <translation>σ 相对初值缩小不足 %1 倍:%2</translation>
    </message>
    <message>
        <source>every alpha sigma shrank at least %1-fold, every eps and nabla sigma at least %2-fold</source>
        <translation>α 的 σ 均至少缩小 %1 倍,ε 和 ∇ 的 σ 均至少缩小 %2 倍</translation>
    </message>
    <message>
        <source>alpha has not converged to the tolerance U &lt;= %1" (k = 2): %2</source>
        <translation>α 未收敛到容差 U ≤ %1″(k = 2):%2</translation>
    </message>
    <message>
        <source>every alpha axis converged to U &lt;= %1" (k = 2)</source>
        <translation>α 各轴均已收敛到 U ≤ %1″(k = 2)</translation>
    </message>
    <message>
        <source>clock fit of %1: rms residual %2 us above %3 us: star times are not trustworthy</source>
        <translation>%1 的时钟拟合:均方根残差 %2 µs,超过 %3 µs:星时间不可信</translation>
    </message>
    <message>
        <source>clock fit of %1: rms residual %2 us above %3 us</source>
        <translation>%1 的时钟拟合:均方根残差 %2 µs,超过 %3 µs</translation>
    </message>
    <message>
        <source>IMU clock rate not applied to every sample</source>
        <translation>IMU 时钟速率未用于全部采样</translation>
    </message>
    <message>
        <source>%1 % of the IMU samples kept their interval on the IMU clock, which runs %2 ppm against TAI: the accelerometer bias may be off by up to %3 ug, more than %4 sigma (%5 ug)</source>
        <translation>%1 % 的 IMU 采样间隔仍按 IMU 时钟计(该时钟相对 TAI 偏 %2 ppm):加速度计零偏可能偏差达 %3 µg,超过 %4 sigma(%5 µg)</translation>
    </message>
    <message>
        <source>IMU clock rate unknown</source>
        <translation>IMU 时钟速率未知</translation>
    </message>
    <message>
        <source>IMU clock rate as stated</source>
        <translation>IMU 时钟速率按给定值</translation>
    </message>
    <message>
        <source>the IMU clock is not related to TAI (no TIME_SYNC) and its rate was not stated: nabla includes the clock's rate error, %1 ug per ppm (a %2 ppm crystal: %3 ug; nabla sigma %4 ug). A PPS/TIME_SYNC link or the stated rate (--imu-clock-ppm) removes it</source>
        <translation>IMU 时钟未与 TAI 关联(无 TIME_SYNC),也未给定其速率:nabla 含时钟速率误差,每 ppm %1 µg(%2 ppm 晶振:%3 µg;nabla sigma %4 µg)。PPS/TIME_SYNC 链路或给定速率(--imu-clock-ppm)可消除</translation>
    </message>
    <message>
        <source>the IMU sample intervals were corrected by the stated clock rate of %1 ppm (no TIME_SYNC: not measured)</source>
        <translation>IMU 采样间隔已按给定的时钟速率 %1 ppm 修正(无 TIME_SYNC:未实测)</translation>
    </message>
    <message>
        <source>Velocity residuals too large (zero-velocity NIS)</source>
        <translation>速度残差过大(零速 NIS)</translation>
    </message>
    <message>
        <source>Velocity residuals small (zero-velocity NIS)</source>
        <translation>速度残差偏小(零速 NIS)</translation>
    </message>
    <message>
        <source>Velocity residuals consistent (zero-velocity NIS)</source>
        <translation>速度残差一致(零速 NIS)</translation>
    </message>
    <message>
        <source>Zero-velocity NIS not tested</source>
        <translation>未检验零速 NIS</translation>
    </message>
    <message>
        <source>IMU samples flagged faulty</source>
        <translation>IMU 采样被标记为故障</translation>
    </message>
    <message>
        <source>%1 zero-velocity updates: too few for a NIS test (at least %2)</source>
        <translation>%1 次零速更新:次数太少,无法进行 NIS 检验(至少 %2 次)</translation>
    </message>
    <message>
        <source>zero-velocity NIS mean %1 per degree of freedom over %2 updates, %3 % interval [%4, %5]</source>
        <translation>%2 次零速更新的 NIS 均值为每自由度 %1,%3 % 区间 [%4, %5]</translation>
    </message>
    <message>
        <source>: the velocity residuals are larger than the filter expects (an accelerometer scale or axis error, a moving base, or zero_velocity.sigma_m_s too small)</source>
        <translation>:速度残差大于滤波器的预期(加速度计标度或轴向误差、基座在运动,或 zero_velocity.sigma_m_s 过小)</translation>
    </message>
    <message>
        <source>: smaller than zero_velocity.sigma_m_s implies (an upper bound: the reference is exact on a static base)</source>
        <translation>:小于 zero_velocity.sigma_m_s 所对应的值(该值是上限:静止基座上的零速参考是精确的)</translation>
    </message>
    <message>
        <source>%1 of %2 IMU samples (%3 %) flagged GYRO_FAULT, ACCEL_FAULT or saturated by the sensor were used</source>
        <translation>已使用 %2 个 IMU 采样中被传感器标记为 GYRO_FAULT、ACCEL_FAULT 或饱和的 %1 个(%3 %)</translation>
    </message>
    <message>
        <source>: more than %1 %, the estimate cannot be trusted</source>
        <translation>:超过 %1 %,估计结果不可信</translation>
    </message>
    <message>
        <source>zero-velocity NIS mean %1 per degree of freedom over the %2 updates from t = %3 s to %4 s, above %5 (the %6 % bound over %7 windows of %2 updates)</source>
        <translation>从 t = %3 s 到 %4 s 的 %2 次零速更新的 NIS 均值为每自由度 %1,高于 %5(%7 个各含 %2 次更新的窗口合计的 %6 % 界限)</translation>
    </message>
    <message>
        <source>IMU tilt far from the stated attitude</source>
        <translation>IMU 倾斜与给定姿态相差过大</translation>
    </message>
    <message>
        <source>Installation far outside its prior</source>
        <translation>安装误差远超其先验</translation>
    </message>
    <message>
        <source>Star-IMU time offset beyond its prior</source>
        <translation>星敏-IMU 时间偏差超出其先验</translation>
    </message>
    <message>
        <source>Star-IMU time offset not determined</source>
        <translation>星敏-IMU 时间偏差未确定</translation>
    </message>
    <message>
        <source>Uncertainty budget not computed</source>
        <translation>未计算不确定度评定</translation>
    </message>
    <message>
        <source>Filter sigma too small (Monte Carlo check)</source>
        <translation>滤波器 σ 偏小(蒙特卡洛检验)</translation>
    </message>
    <message>
        <source>sigma shrank only %1-fold from its initial value (at least %2-fold expected; the plan or the star data did not make these states observable)</source>
        <translation>σ 相对初值仅缩小 %1 倍(至少应缩小 %2 倍;计划或星数据未使这些状态可观)</translation>
    </message>
    <message>
        <source>alpha has not converged to the tolerance U &lt;= %1" (k = 2, uncertainty budget, guard band %3": U &lt;= %4"): %2</source>
        <translation>α 未收敛到容差 U ≤ %1″(k = 2,不确定度评定,保护带 %3″:U ≤ %4″):%2</translation>
    </message>
    <message>
        <source>alpha has not converged to the tolerance U &lt;= %1" (k = 2, uncertainty budget, simple acceptance): %2</source>
        <translation>α 未收敛到容差 U ≤ %1″(k = 2,不确定度评定,简单接受):%2</translation>
    </message>
    <message>
        <source>every alpha axis converged to U &lt;= %1" (k = 2, uncertainty budget, guard band %2": U &lt;= %3")</source>
        <translation>α 各轴均收敛到 U ≤ %1″(k = 2,不确定度评定,保护带 %2″:U ≤ %3″)</translation>
    </message>
    <message>
        <source>every alpha axis converged to U &lt;= %1" (k = 2, uncertainty budget, simple acceptance)</source>
        <translation>α 各轴均收敛到 U ≤ %1″(k = 2,不确定度评定,简单接受)</translation>
    </message>
    <message>
        <source>the uncertainty budget could not be computed (%1): U is the filter's 2 sigma alone, without the inputs it takes as exact</source>
        <translation>无法计算不确定度评定(%1):U 仅为滤波器的 2σ,未包含滤波器视为精确的输入</translation>
    </message>
    <message>
        <source>the Monte Carlo check of this plan (%1 runs) found the filter's sigma too small: NEES %2 above %3 (the band of the nine states); the budget scales those sigmas by sqrt(NEES)</source>
        <translation>本计划的蒙特卡洛检验(%1 次)发现滤波器 σ 偏小:NEES %2 高于 %3(九个状态的区间);不确定度评定按 √NEES 放大这些 σ</translation>
    </message>
    <message>
        <source>the alignment found the IMU %1 deg from the vertical the scenario states (pitch %2, roll %3 deg stated; pitch %4, roll %5 deg found; limit %6 deg): the axis maps (--imu-axes, --star-axes) are the likely cause, or the scenario's initial attitude</source>
        <translation>对准得到的 IMU 垂线与场景给定的相差 %1°(给定俯仰 %2°、横滚 %3°;求得俯仰 %4°、横滚 %5°;限值 %6°):很可能是轴映射(--imu-axes、--star-axes)有误,或场景的初始姿态有误</translation>
    </message>
    <message>
        <source>the installation estimate is far outside its stated prior (more than %1 sigma): %2: the axis maps (--imu-axes, --star-axes) are the likely cause, or the stated installation prior is too small</source>
        <translation>安装误差估计远超给定先验(超过 %1 sigma):%2:很可能是轴映射(--imu-axes、--star-axes)有误,或给定的安装误差先验过小</translation>
    </message>
    <message>
        <source>the star frames of the turn at t = %1-%2 s say the star times are %3 ms off the IMU's, but the time-offset state had settled at %4 +- %5 ms: the offset changed (a star clock drifting against the IMU's?), the star times are not trustworthy; relate the clocks (TIME_SYNC)</source>
        <translation>t = %1-%2 s 转动中的星图帧表明星时间相对 IMU 偏 %3 ms,但时间偏差状态已稳定在 %4 ± %5 ms:偏差发生了变化(星敏时钟相对 IMU 时钟漂移?),星时间不可信;请关联两时钟(TIME_SYNC)</translation>
    </message>
    <message>
        <source>the star frames of the turn at t = %1-%2 s fit best with star times %3 ms off the IMU's, the end of the range searched (+-%4 ms): the star-IMU time offset lies beyond it and was not found; relate the clocks (TIME_SYNC, or the star log's --star-offset-ms)</source>
        <translation>t = %1-%2 s 转动中的星图帧在星时间相对 IMU 偏 %3 ms 时最吻合,已到搜索范围的边界(±%4 ms):星敏-IMU 时间偏差超出该范围,未能找到;请关联两时钟(TIME_SYNC,或星图日志的 --star-offset-ms)</translation>
    </message>
    <message>
        <source>the star times are %1 ms off the IMU's (search after the turn at t = %2-%3 s), beyond the time-offset state's prior of %4 ms; the state restarted there and ended at %5 +- %6 ms (the stars of that turn were lost: relate the clocks, TIME_SYNC or the star log's --star-offset-ms)</source>
        <translation>星时间相对 IMU 偏 %1 ms(t = %2-%3 s 转动后的搜索),超出时间偏差状态的先验 %4 ms;该状态已从此处重新开始,最终为 %5 ± %6 ms(该次转动中的星已丢失:请关联两时钟,TIME_SYNC 或星图日志的 --star-offset-ms)</translation>
    </message>
    <message>
        <source>the star times are %1 ms off the IMU's (search after the turn at t = %2-%3 s), beyond the time-offset state's prior of %4 ms; the state restarted there but ended at %5 +- %6 ms, which disagrees: the star times are not trustworthy</source>
        <translation>星时间相对 IMU 偏 %1 ms(t = %2-%3 s 转动后的搜索),超出时间偏差状态的先验 %4 ms;该状态已从此处重新开始,但最终为 %5 ± %6 ms,与之不符:星时间不可信</translation>
    </message>
    <message>
        <source>the star-IMU time offset was not determined (%1 +- %2 ms against a prior of %3 ms): no star was seen while the body turned, so an offset beyond the prior would go unseen</source>
        <translation>星敏-IMU 时间偏差未能确定(%1 ± %2 ms,先验 %3 ms):转动期间未见到星,超出先验的偏差将无法发现</translation>
    </message>
    <message>
        <source>Noise understated: sigmas too small</source>
        <translation>噪声设定偏小:σ 过小</translation>
    </message>
    <message>
        <source>Noise overstated: sigmas pessimistic</source>
        <translation>噪声设定偏大:σ 偏保守</translation>
    </message>
    <message>
        <source>Noise as stated</source>
        <translation>噪声与设定一致</translation>
    </message>
    <message>
        <source>Noise not checked</source>
        <translation>未检查噪声</translation>
    </message>
    <message>
        <source>star noise</source>
        <translation>星点噪声</translation>
    </message>
    <message>
        <source> (x, y, z)</source>
        <translation>(x、y、z)</translation>
    </message>
    <message>
        <source>the gyro increments (1-s blocks)</source>
        <translation>陀螺增量(1 s 数据块)</translation>
    </message>
    <message>
        <source>the velocity innovations (between zero-velocity updates)</source>
        <translation>速度新息(零速更新之间)</translation>
    </message>
    <message>
        <source>the star residuals (about each static stretch's best-fitting attitude)</source>
        <translation>星点残差(相对每段静止数据的最佳拟合姿态)</translation>
    </message>
    <message>
        <source>%1 (%2): the scenario states %3 %7, the data show %4 %7%5, %6x more, from %8 of %9 s of static segments: the filter's sigmas are too small; set %2 to the data's value</source>
        <translation>%1(%2):场景给定 %3 %7,数据显示 %4 %7%5,大 %6 倍,依据 %9 s 静止段的%8:滤波器的 σ 过小;请将 %2 设为数据给出的值</translation>
    </message>
    <message>
        <source>%1 (%2): the scenario states %3 %7, the data show %4 %7%5, %6x less, from %8 of %9 s of static segments: the filter's sigmas are pessimistic; set %2 to the data's value</source>
        <translation>%1(%2):场景给定 %3 %7,数据显示 %4 %7%5,小 %6 倍,依据 %9 s 静止段的%8:滤波器的 σ 偏保守;请将 %2 设为数据给出的值</translation>
    </message>
    <message>
        <source>the scenario's noise is within %1x of what the static data show: %2 (stated / data)</source>
        <translation>场景噪声与静止数据所示相差在 %1 倍以内:%2(给定 / 数据)</translation>
    </message>
    <message>
        <source>too little static data to check %1 (%2 s of static IMU data)</source>
        <translation>静止数据太少,无法检查 %1(静止 IMU 数据 %2 s)</translation>
    </message>
</context>
<context>
    <name>starcal::SkyView</name>
    <message>
        <source> (below horizon)</source>
        <translation> (地平线以下)</translation>
    </message>
    <message>
        <source>Sun</source>
        <translation>太阳</translation>
    </message>
    <message>
        <source>Moon</source>
        <translation>月亮</translation>
    </message>
</context>
<context>
    <name>starcal::gui::AllanPlot</name>
    <message>
        <source>τ [s]</source>
        <translation>τ [s]</translation>
    </message>
    <message>
        <source>Allan deviation [%1]</source>
        <translation>Allan 标准差 [%1]</translation>
    </message>
</context>
<context>
    <name>starcal::gui::DesignDialog</name>
    <message>
        <source>Design plan</source>
        <translation>设计计划</translation>
    </message>
    <message>
        <source>1-sigma to reach, display units: alpha=1,1,3[,eps=...,nabla=...] or alpha_z=3</source>
        <translation>要达到的 1σ,显示单位:alpha=1,1,3[,eps=...,nabla=...] 或 alpha_z=3</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>目标</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>转台</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>轴</translation>
    </message>
    <message>
        <source> deg/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source> deg/s²</source>
        <translation> °/s²</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <source>Max rate</source>
        <translation>最大角速度</translation>
    </message>
    <message>
        <source>Max acceleration</source>
        <translation>最大角加速度</translation>
    </message>
    <message>
        <source>Settle</source>
        <translation>稳定时间</translation>
    </message>
    <message>
        <source>Max duration</source>
        <translation>最长时长</translation>
    </message>
    <message>
        <source>&amp;Design</source>
        <translation>设计(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Cancel search</source>
        <translation>取消搜索(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Load into plan editor</source>
        <translation>载入计划编辑器(&amp;L)</translation>
    </message>
    <message>
        <source>Design failed: %1</source>
        <translation>设计失败:%1</translation>
    </message>
    <message>
        <source>Search cancelled.
</source>
        <translation>搜索已取消。
</translation>
    </message>
    <message>
        <source>Reached: a %1 s plan (the paper plan takes %2 s), %3 predictions in %4 s.
</source>
        <translation>已达到:%1 s 的计划(论文计划需 %2 s),%4 s 内进行了 %3 次预测。
</translation>
    </message>
    <message>
        <source>Not reached within the limits:
%1
Best plan found: %2 s.
</source>
        <translation>在限制范围内未达到:
%1
找到的最佳计划:%2 s。
</translation>
    </message>
    <message>
        <source>
state      target    designed  paper plan
</source>
        <translation>
状态       目标      设计计划  论文计划
</translation>
    </message>
    <message>
        <source>Reached</source>
        <translation>已达到</translation>
    </message>
    <message>
        <source>Not reached</source>
        <translation>未达到</translation>
    </message>
</context>
<context>
    <name>starcal::gui::FinalTable</name>
    <message>
        <source>&lt;b&gt;Final estimates&lt;/b&gt;</source>
        <translation>&lt;b&gt;最终估计&lt;/b&gt;</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>估计</translation>
    </message>
    <message>
        <source>Truth</source>
        <translation>真值</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>误差</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>&lt;b&gt;Estimates when stopped at t = %1 s&lt;/b&gt;</source>
        <translation>&lt;b&gt;停止于 t = %1 秒时的估计&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Final estimates (t = %1 s)&lt;/b&gt;</source>
        <translation>&lt;b&gt;最终估计 (t = %1 秒)&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Estimates at t = %1 s&lt;/b&gt;</source>
        <translation>&lt;b&gt;t = %1 秒时的估计&lt;/b&gt;</translation>
    </message>
    <message>
        <source>show φ, δV</source>
        <translation>显示 φ、δV</translation>
    </message>
    <message>
        <source>The attitude and velocity errors: navigation states, not calibration results</source>
        <translation>姿态误差与速度误差:导航状态,不是标定结果</translation>
    </message>
</context>
<context>
    <name>starcal::gui::HealthPanel</name>
    <message>
        <source>Counter</source>
        <translation>计数项</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>值</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>链路</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>Frames decoded</source>
        <translation>已解码帧</translation>
    </message>
    <message>
        <source>IMU frames / samples</source>
        <translation>IMU 帧 / 采样</translation>
    </message>
    <message>
        <source>Star frames / used / stale</source>
        <translation>星图帧 / 已用 / 过时</translation>
    </message>
    <message>
        <source>Stars used / gated</source>
        <translation>已用星 / 门限剔除</translation>
    </message>
    <message>
        <source>Truth frames</source>
        <translation>真值帧</translation>
    </message>
    <message>
        <source>Frames lost (gaps)</source>
        <translation>丢失帧(间断)</translation>
    </message>
    <message>
        <source>Duplicates dropped</source>
        <translation>丢弃的重复帧</translation>
    </message>
    <message>
        <source>Late used / discarded</source>
        <translation>迟到帧 已用 / 丢弃</translation>
    </message>
    <message>
        <source>CRC failures (hdr / payload)</source>
        <translation>CRC 错误(帧头 / 载荷)</translation>
    </message>
    <message>
        <source>Bytes skipped</source>
        <translation>跳过的字节</translation>
    </message>
    <message>
        <source>Clock steps</source>
        <translation>时钟跳变</translation>
    </message>
    <message>
        <source>IMU gaps bridged</source>
        <translation>已桥接的 IMU 间断</translation>
    </message>
    <message>
        <source>Device faults</source>
        <translation>设备故障</translation>
    </message>
    <message>
        <source>Latency p50/p99/max</source>
        <translation>延迟 p50/p99/最大</translation>
    </message>
    <message>
        <source>Last data</source>
        <translation>最近数据</translation>
    </message>
    <message>
        <source>Recorded</source>
        <translation>已记录</translation>
    </message>
    <message>
        <source>Stream</source>
        <translation>数据流</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>帧</translation>
    </message>
    <message>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <source>Lost</source>
        <translation>丢失</translation>
    </message>
    <message>
        <source>Late</source>
        <translation>迟到</translation>
    </message>
    <message>
        <source>Dup.</source>
        <translation>重复</translation>
    </message>
    <message>
        <source>Clock</source>
        <translation>时钟</translation>
    </message>
    <message>
        <source>Frames missing now (gaps minus late arrivals)</source>
        <translation>当前缺失的帧(间断减去迟到帧)</translation>
    </message>
    <message>
        <source>Clock steps: backwards, jumps, announced discontinuities, time-base changes</source>
        <translation>时钟跳变:倒退、跳跃、声明的不连续、时基变化</translation>
    </message>
    <message>
        <source>&lt;b&gt;Streams&lt;/b&gt;</source>
        <translation>&lt;b&gt;数据流&lt;/b&gt;</translation>
    </message>
    <message>
        <source>No live session yet</source>
        <translation>尚无实时会话</translation>
    </message>
    <message>
        <source>Replay, t = %1 s</source>
        <translation>回放,t = %1 秒</translation>
    </message>
    <message>
        <source>Live, t = %1 s</source>
        <translation>实时,t = %1 秒</translation>
    </message>
    <message>
        <source>(no DEVICE_INFO yet)</source>
        <translation>(尚无 DEVICE_INFO)</translation>
    </message>
    <message>
        <source> (simulated, truth %1)</source>
        <translation> (仿真,真值%1)</translation>
    </message>
    <message>
        <source>on</source>
        <translation>开</translation>
    </message>
    <message>
        <source>off</source>
        <translation>关</translation>
    </message>
    <message>
        <source>%1 / %2 / %3 ms</source>
        <translation>%1 / %2 / %3 毫秒</translation>
    </message>
    <message>
        <source>%1 s ago</source>
        <translation>%1 秒前</translation>
    </message>
    <message>
        <source>%1 records, %2 MB</source>
        <translation>%1 条记录,%2 MB</translation>
    </message>
    <message numerus="yes">
        <source>%n gap(s)</source>
        <translation><numerusform>%n 处间断</numerusform></translation>
    </message>
    <message>
        <source>Frame rate in the device's time over the last second</source>
        <translation>按设备时间计的最近一秒帧率</translation>
    </message>
</context>
<context>
    <name>starcal::gui::InnovationPlot</name>
    <message>
        <source>Star innovations</source>
        <translation>星观测新息</translation>
    </message>
    <message>
        <source>innovation [arcsec]</source>
        <translation>新息 [角秒]</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>时间 [s]</translation>
    </message>
    <message>
        <source>NIS [-]</source>
        <translation>NIS [-]</translation>
    </message>
    <message>
        <source>x (accepted)</source>
        <translation>x(接受)</translation>
    </message>
    <message>
        <source>y (accepted)</source>
        <translation>y(接受)</translation>
    </message>
    <message>
        <source>NIS accepted</source>
        <translation>NIS 接受</translation>
    </message>
    <message>
        <source>NIS rejected</source>
        <translation>NIS 剔除</translation>
    </message>
    <message>
        <source>beyond the range</source>
        <translation>超出范围</translation>
    </message>
</context>
<context>
    <name>starcal::gui::LinkSettingsPanel</name>
    <message>
        <source>UDP (receive datagrams)</source>
        <translation>UDP(接收数据报)</translation>
    </message>
    <message>
        <source>TCP client (connect to the device)</source>
        <translation>TCP 客户端(连接设备)</translation>
    </message>
    <message>
        <source>TCP listen (the device connects)</source>
        <translation>TCP 监听(设备连接本机)</translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation>串口</translation>
    </message>
    <message>
        <source>UDP and TCP listen: the local address to bind (127.0.0.1 = this computer only; 0.0.0.0 accepts every network). TCP client: the device's address.</source>
        <translation>UDP 与 TCP 监听:要绑定的本地地址(127.0.0.1 = 仅本机;0.0.0.0 接受所有网络)。TCP 客户端:设备的地址。</translation>
    </message>
    <message>
        <source>0..65535; 0 lets a listener pick a free port (shown once it listens)</source>
        <translation>0..65535;0 表示监听端自选空闲端口(监听后显示)</translation>
    </message>
    <message>
        <source>Record to</source>
        <translation>记录到</translation>
    </message>
    <message>
        <source>a new timestamped file under %1</source>
        <translation>%1 下带时间戳的新文件</translation>
    </message>
    <message>
        <source>A new file (an existing one is never overwritten); empty = a timestamped file in the application's recordings folder</source>
        <translation>新文件(不会覆盖已有文件);留空 = 应用记录目录中带时间戳的文件</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Choose the recording file</source>
        <translation>选择记录文件</translation>
    </message>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <source>never</source>
        <translation>从不</translation>
    </message>
    <message>
        <source>The session ends after this long without data (counted from the first data)</source>
        <translation>无数据达到此时长后会话结束(从首个数据起算)</translation>
    </message>
    <message>
        <source>Host</source>
        <translation>主机</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>端口</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>Baud rate</source>
        <translation>波特率</translation>
    </message>
    <message>
        <source>Transport</source>
        <translation>传输方式</translation>
    </message>
    <message>
        <source>Idle timeout</source>
        <translation>空闲超时</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>地址</translation>
    </message>
    <message>
        <source>Record the session to</source>
        <translation>会话记录到</translation>
    </message>
    <message>
        <source>StarCal recordings (*.scr)</source>
        <translation>StarCal 记录 (*.scr)</translation>
    </message>
    <message>
        <source>give a host address</source>
        <translation>请给出主机地址</translation>
    </message>
</context>
<context>
    <name>starcal::gui::MainWindow</name>
    <message>
        <source>Idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>已拒绝:%1</translation>
    </message>
    <message>
        <source>Estimation</source>
        <translation>估计</translation>
    </message>
    <message>
        <source>Innovations &amp;&amp; stars</source>
        <translation>新息与星点</translation>
    </message>
    <message>
        <source>Observability</source>
        <translation>可观测性</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>场景</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>转位方案</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>New from &amp;preset</source>
        <translation>从预设新建(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>Open scenario or plan</source>
        <translation>打开场景或方案</translation>
    </message>
    <message>
        <source>JSON files (*.json)</source>
        <translation>JSON 文件 (*.json)</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Save scenario</source>
        <translation>保存场景(&amp;S)</translation>
    </message>
    <message>
        <source>Save scenario</source>
        <translation>保存场景</translation>
    </message>
    <message>
        <source>Save scenario &amp;as…</source>
        <translation>场景另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>Save &amp;plan as…</source>
        <translation>方案另存为(&amp;P)…</translation>
    </message>
    <message>
        <source>Save plan</source>
        <translation>保存方案</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>导出(&amp;X)</translation>
    </message>
    <message>
        <source>Calibration &amp;report (PDF)…</source>
        <translation>标定报告 (PDF)(&amp;R)…</translation>
    </message>
    <message>
        <source>Calibration report</source>
        <translation>标定报告</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>PDF 文件 (*.pdf)</translation>
    </message>
    <message>
        <source>Time series (&amp;CSV)…</source>
        <translation>时间序列 (CSV)(&amp;C)…</translation>
    </message>
    <message>
        <source>Time series</source>
        <translation>时间序列</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <source>All &amp;plots (PNG, PDF, SVG)…</source>
        <translation>全部曲线 (PNG、PDF、SVG)(&amp;P)…</translation>
    </message>
    <message>
        <source>Folder for the plots</source>
        <translation>曲线保存目录</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) written to %1</source>
        <translation><numerusform>已写入 %n 个文件到 %1</numerusform></translation>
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
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>开始(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Pause / resume</source>
        <translation>暂停 / 继续(&amp;P)</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>停止(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Monte Carlo…</source>
        <translation>蒙特卡洛(&amp;M)…</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Estimate vs truth (instead of error ±3σ)</source>
        <translation>估计值与真值(代替误差 ±3σ)(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>设置(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>The language changes at the next start.</source>
        <translation>语言将在下次启动时生效。</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About StarCal</source>
        <translation>关于 StarCal(&amp;A)</translation>
    </message>
    <message>
        <source>About StarCal</source>
        <translation>关于 StarCal</translation>
    </message>
    <message>
        <source>&lt;b&gt;StarCal&lt;/b&gt; %1&lt;br&gt;Calibration of a strapdown INS with a star sensor: the 15-state Kalman filter of Xu et al. (2022).</source>
        <translation>&lt;b&gt;StarCal&lt;/b&gt; %1&lt;br&gt;捷联惯导与星敏感器联合标定:Xu 等 (2022) 的 15 维卡尔曼滤波。</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存的修改</translation>
    </message>
    <message>
        <source>The scenario has changes. Discard them?</source>
        <translation>场景已修改。放弃修改吗?</translation>
    </message>
    <message>
        <source>Plan loaded from %1</source>
        <translation>已从 %1 载入方案</translation>
    </message>
    <message>
        <source>Scenario loaded from %1</source>
        <translation>已从 %1 载入场景</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <source>the plan is invalid: %1</source>
        <translation>方案无效:%1</translation>
    </message>
    <message>
        <source>StarCal</source>
        <translation>StarCal</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>无法开始:%1</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>已暂停</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>Export plot…</source>
        <translation>导出曲线…</translation>
    </message>
    <message>
        <source>Fit data</source>
        <translation>适应数据</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>导出曲线</translation>
    </message>
    <message>
        <source>PNG image (*.png);;PDF document (*.pdf);;SVG drawing (*.svg)</source>
        <translation>PNG 图像 (*.png);;PDF 文档 (*.pdf);;SVG 图形 (*.svg)</translation>
    </message>
    <message>
        <source>no run to export yet</source>
        <translation>尚无可导出的运行</translation>
    </message>
    <message>
        <source>Running: %1 %, %2 s left</source>
        <translation>运行中:%1 %,剩余 %2 秒</translation>
    </message>
    <message>
        <source>Running: %1 %</source>
        <translation>运行中:%1 %</translation>
    </message>
    <message>
        <source>Sky</source>
        <translation>天空</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>链路</translation>
    </message>
    <message>
        <source>Procedure</source>
        <translation>操作步骤</translation>
    </message>
    <message>
        <source>Link health</source>
        <translation>链路状态</translation>
    </message>
    <message>
        <source>Replaying %1 (scenario %2)</source>
        <translation>正在回放 %1(场景 %2)</translation>
    </message>
    <message>
        <source>Listening on %1</source>
        <translation>正在监听 %1</translation>
    </message>
    <message>
        <source>Session stopped: %1</source>
        <translation>会话已停止:%1</translation>
    </message>
    <message>
        <source>Session ended: %1</source>
        <translation>会话结束:%1</translation>
    </message>
    <message>
        <source>A live device does not wait: pause is not available for a live link (Stop ends the session)</source>
        <translation>实时设备不会等待:实时链路不能暂停(停止将结束会话)</translation>
    </message>
    <message>
        <source>A live session runs at the device's pace</source>
        <translation>实时会话以设备的节奏运行</translation>
    </message>
    <message>
        <source>The language changes when this run has ended and the window is rebuilt, or at the next start.</source>
        <translation>运行结束后重建窗口时或下次启动时切换语言。</translation>
    </message>
    <message>
        <source>Error ±3σ</source>
        <translation>误差 ±3σ</translation>
    </message>
    <message>
        <source>Estimate vs truth</source>
        <translation>估计值与真值</translation>
    </message>
    <message>
        <source>Error / σ</source>
        <translation>误差 / σ</translation>
    </message>
    <message>
        <source>log |error| with σ</source>
        <translation>对数 |误差| 与 σ</translation>
    </message>
    <message>
        <source>Converged view</source>
        <translation>收敛视图</translation>
    </message>
    <message>
        <source>The last part of the run, from where every σ came within 1.5 times its final value</source>
        <translation>运行的最后一段:从各 σ 都降到其最终值 1.5 倍以内处开始</translation>
    </message>
    <message>
        <source>Wheel: time zoom · Ctrl+wheel: value zoom · Shift+drag: box zoom · double click: fit · click a legend entry: hide it</source>
        <translation>滚轮:缩放时间 · Ctrl+滚轮:缩放数值 · Shift+拖动:框选缩放 · 双击:适应数据 · 单击图例:隐藏曲线</translation>
    </message>
    <message>
        <source>View:</source>
        <translation>视图:</translation>
    </message>
    <message>
        <source>&amp;Converged view</source>
        <translation>收敛视图(&amp;C)</translation>
    </message>
    <message>
        <source>The data have no truth: the estimate is drawn with its ±3σ band</source>
        <translation>数据无真值:绘制估计值及其 ±3σ 带</translation>
    </message>
    <message>
        <source>Run stopped at t = %1 s: %2</source>
        <translation>运行在 t = %1 s 停止:%2</translation>
    </message>
    <message>
        <source>Run finished: %1 s, %2 stars used, %3 rejected: %4</source>
        <translation>运行完成:%1 s,使用星 %2,拒绝 %3:%4</translation>
    </message>
    <message>
        <source>&amp;Design plan…</source>
        <translation>设计计划(&amp;D)…</translation>
    </message>
    <message>
        <source>Design plan</source>
        <translation>设计计划</translation>
    </message>
    <message>
        <source>Wheel: zoom t · Ctrl+wheel: zoom y · Shift+drag: box · double click: fit · click legend: hide</source>
        <translation>滚轮:缩放 t · Ctrl+滚轮:缩放 y · Shift+拖动:框选 · 双击:适应 · 点击图例:隐藏</translation>
    </message>
    <message>
        <source>Device log: choose the IMU log and the star log</source>
        <translation>设备日志:请选择 IMU 日志和星敏感器日志</translation>
    </message>
    <message>
        <source>IMU log %1, star log %2%3 (%4 IMU samples, %5 star frames, %6 attitude records)</source>
        <translation>IMU 日志 %1,星敏感器日志 %2%3(%4 个 IMU 采样,%5 帧星图,%6 条姿态记录)</translation>
    </message>
    <message>
        <source>, clock pairs %1</source>
        <translation>,时钟对 %1</translation>
    </message>
    <message>
        <source>Device log: %1</source>
        <translation>设备日志:%1</translation>
    </message>
    <message>
        <source>Device logs imported: %1</source>
        <translation>已导入设备日志:%1</translation>
    </message>
    <message>
        <source>Importing</source>
        <translation>正在导入</translation>
    </message>
    <message>
        <source>Importing the device logs %1 and %2…</source>
        <translation>正在导入设备日志 %1 和 %2…</translation>
    </message>
    <message>
        <source>Device logs unchanged since their import: replaying %1 (%2)</source>
        <translation>设备日志自导入以来未变:回放 %1(%2)</translation>
    </message>
    <message>
        <source>JSON files (*.json);;StarCal recordings (*.scr)</source>
        <translation>JSON 文件 (*.json);;StarCal 录制文件 (*.scr)</translation>
    </message>
    <message>
        <source>%1: the scenario being edited is kept; the replay runs the recording's own scenario (%2)</source>
        <translation>%1:保留正在编辑的场景;回放使用录制文件自身的场景(%2)</translation>
    </message>
    <message numerus="yes">
        <source>Recording %1 opened: its scenario %2 (%n plan segments) is in the plan editor</source>
        <translation><numerusform>已打开录制文件 %1:其场景 %2(计划 %n 段)已载入计划编辑器</numerusform></translation>
    </message>
    <message>
        <source>Uncertainty budget…</source>
        <translation>不确定度评定…</translation>
    </message>
    <message>
        <source>The data ended: computing the uncertainty budget (twin runs of the plan and a Monte Carlo check)…</source>
        <translation>数据结束:正在计算不确定度评定(计划的孪生运行与蒙特卡洛检验)…</translation>
    </message>
    <message>
        <source>&amp;IMU noise…</source>
        <translation>IMU 噪声(&amp;I)…</translation>
    </message>
    <message>
        <source>Use IMU noise figures</source>
        <translation>使用 IMU 噪声参数</translation>
    </message>
    <message>
        <source>&amp;Presentation mode</source>
        <translation>演示模式(&amp;P)</translation>
    </message>
    <message>
        <source>◀ &amp;Previous step</source>
        <translation>◀ 上一步(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Next step ▶</source>
        <translation>下一步(&amp;N) ▶</translation>
    </message>
    <message>
        <source>&amp;End lesson</source>
        <translation>结束课程(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Lessons</source>
        <translation>课程(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;%1. %2</source>
        <translation>&amp;%1. %2</translation>
    </message>
    <message numerus="yes">
        <source>%n step(s)</source>
        <translation><numerusform>%n 步</numerusform></translation>
    </message>
    <message>
        <source>No lesson %1: the lessons are 1 to %2</source>
        <translation>没有第 %1 课:课程编号为 1 到 %2</translation>
    </message>
    <message>
        <source>Lesson %1 has no step %2: its steps are 1 to %3</source>
        <translation>第 %1 课没有第 %2 步:步骤编号为 1 到 %3</translation>
    </message>
    <message>
        <source>Lesson %1, step %2: %3</source>
        <translation>第 %1 课第 %2 步:%3</translation>
    </message>
    <message>
        <source>Lesson %1: %2 · step %3 of %4: %5</source>
        <translation>第 %1 课:%2 · 第 %3 步(共 %4 步):%5</translation>
    </message>
</context>
<context>
    <name>starcal::gui::MonteCarloWindow</name>
    <message>
        <source>StarCal — Monte Carlo</source>
        <translation>StarCal — 蒙特卡洛</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>导出 CSV…</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>场景</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>运行次数</translation>
    </message>
    <message>
        <source>Threads</source>
        <translation>线程数</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Mean error</source>
        <translation>误差均值</translation>
    </message>
    <message>
        <source>Std</source>
        <translation>标准差</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>均方根</translation>
    </message>
    <message>
        <source>Filter σ</source>
        <translation>滤波 σ</translation>
    </message>
    <message>
        <source>NEES</source>
        <translation>NEES</translation>
    </message>
    <message>
        <source>Within 3σ</source>
        <translation>3σ 内比例</translation>
    </message>
    <message>
        <source>NEES: mean of error²/σ² over the runs (1 when the filter's σ is right).</source>
        <translation>NEES:各次运行 误差²/σ² 的均值(滤波 σ 正确时为 1)。</translation>
    </message>
    <message>
        <source>Histogram of the final error of</source>
        <translation>最终误差直方图:</translation>
    </message>
    <message>
        <source>%1 of %2 runs</source>
        <translation>%1 / %2 次</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;Failed: %1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;失败:%1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>Running…</source>
        <translation>运行中…</translation>
    </message>
    <message>
        <source>Cancelled after %1 runs</source>
        <translation>运行 %1 次后取消</translation>
    </message>
    <message>
        <source>%1 runs</source>
        <translation>%1 次运行</translation>
    </message>
    <message>
        <source>, %1 thread(s), %2 s</source>
        <translation>,%1 个线程,%2 秒</translation>
    </message>
    <message>
        <source>final error %1 [%2]</source>
        <translation>最终误差 %1 [%2]</translation>
    </message>
    <message>
        <source>runs</source>
        <translation>次数</translation>
    </message>
    <message>
        <source>N(0, filter σ²)</source>
        <translation>N(0, 滤波 σ²)</translation>
    </message>
    <message>
        <source>Export Monte Carlo runs</source>
        <translation>导出蒙特卡洛结果</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
    <message>
        <source>outside the 95 % band [%1, %2] for %3 runs</source>
        <translation>超出 %3 次运行的 95 % 区间 [%1, %2]</translation>
    </message>
    <message>
        <source>NEES [%1, %2]</source>
        <translation>NEES [%1, %2]</translation>
    </message>
    <message>
        <source>; NEES 95 % band [%1, %2]: %3 state(s) outside</source>
        <translation>;NEES 95 % 区间 [%1, %2]:%3 个状态超出</translation>
    </message>
</context>
<context>
    <name>starcal::gui::NoiseDialog</name>
    <message>
        <source>Quantization</source>
        <translation>量化噪声</translation>
    </message>
    <message>
        <source>White noise (ARW / VRW)</source>
        <translation>白噪声(ARW / VRW)</translation>
    </message>
    <message>
        <source>Bias instability</source>
        <translation>零偏不稳定性</translation>
    </message>
    <message>
        <source>Rate random walk</source>
        <translation>速率随机游走</translation>
    </message>
    <message>
        <source>Rate ramp</source>
        <translation>速率斜坡</translation>
    </message>
    <message>
        <source>gyro %1</source>
        <translation>陀螺 %1</translation>
    </message>
    <message>
        <source>accel %1</source>
        <translation>加速度计 %1</translation>
    </message>
    <message>
        <source>never the largest term</source>
        <translation>在任何 τ 处都不是最大项</translation>
    </message>
    <message>
        <source>not in the fit (its best value is 0)</source>
        <translation>未进入拟合(最佳值为 0)</translation>
    </message>
    <message>
        <source>the largest term at one τ only</source>
        <translation>仅在一个 τ 处为最大项</translation>
    </message>
    <message>
        <source>only %1 σ above 0</source>
        <translation>仅比 0 大 %1 σ</translation>
    </message>
    <message>
        <source>too few points to fit</source>
        <translation>点数太少,无法拟合</translation>
    </message>
    <message>
        <source>Too short for the bias instability</source>
        <translation>日志太短,无法得到零偏不稳定性</translation>
    </message>
    <message>
        <source>Not static</source>
        <translation>非静态</translation>
    </message>
    <message>
        <source>Vibration</source>
        <translation>振动</translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation>数据缺口</translation>
    </message>
    <message>
        <source>Clock jumps</source>
        <translation>时钟跳变</translation>
    </message>
    <message>
        <source>Other IMU sources</source>
        <translation>其他 IMU 数据源</translation>
    </message>
    <message>
        <source>Damaged recording</source>
        <translation>录制文件损坏</translation>
    </message>
    <message>
        <source>IMU noise</source>
        <translation>IMU 噪声</translation>
    </message>
    <message>
        <source>a static IMU log (text, any layout import reads) or a recording (.scr)</source>
        <translation>静态 IMU 日志(文本,import 可读取的任意格式)或录制文件(.scr)</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>浏览(&amp;B)…</translation>
    </message>
    <message>
        <source>the layout's</source>
        <translation>按布局</translation>
    </message>
    <message>
        <source>axis map: rfu, frd, flu, a signed permutation such as y,x,-z, or 9 numbers</source>
        <translation>轴映射:rfu、frd、flu,带符号的轴置换(如 y,x,-z),或 9 个数</translation>
    </message>
    <message>
        <source>the file's header</source>
        <translation>文件自身的表头</translation>
    </message>
    <message>
        <source>column map: a header line for a file without one, e.g. t[s] gyro_x[deg/s] ...</source>
        <translation>列映射:为没有表头的文件给出表头行,例如 t[s] gyro_x[deg/s] ...</translation>
    </message>
    <message>
        <source>&amp;Analyse</source>
        <translation>分析(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>取消(&amp;C)</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>Format</source>
        <translation>格式</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>轴</translation>
    </message>
    <message>
        <source>Columns</source>
        <translation>列映射</translation>
    </message>
    <message>
        <source>Open a static log: at least an hour for the white noise, several for the bias instability.</source>
        <translation>打开一个静态日志:白噪声至少需要一小时,零偏不稳定性需要数小时。</translation>
    </message>
    <message>
        <source>Warnings about the log appear here.</source>
        <translation>日志的警告显示在此处。</translation>
    </message>
    <message>
        <source>&amp;Use in scenario</source>
        <translation>用于场景(&amp;U)</translation>
    </message>
    <message>
        <source>put the terms seen on all three axes into the scenario's IMU noise keys (Edit &gt; Undo takes them back)</source>
        <translation>将三个轴上都观测到的噪声项写入场景的 IMU 噪声参数(编辑 &gt; 撤销可恢复)</translation>
    </message>
    <message>
        <source>&amp;Save JSON…</source>
        <translation>保存 JSON(&amp;S)…</translation>
    </message>
    <message>
        <source>Static IMU log</source>
        <translation>静态 IMU 日志</translation>
    </message>
    <message>
        <source>IMU logs and recordings (*.txt *.csv *.dat *.imu *.scr);;All files (*)</source>
        <translation>IMU 日志和录制文件 (*.txt *.csv *.dat *.imu *.scr);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Save the noise report</source>
        <translation>保存噪声报告</translation>
    </message>
    <message>
        <source>JSON files (*.json)</source>
        <translation>JSON 文件 (*.json)</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>无法写入 %1:%2</translation>
    </message>
    <message>
        <source>Choose a log first.</source>
        <translation>请先选择日志文件。</translation>
    </message>
    <message>
        <source>Reading and analysing %1…</source>
        <translation>正在读取并分析 %1…</translation>
    </message>
    <message>
        <source>The log could not be analysed: %1</source>
        <translation>无法分析该日志:%1</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <source>%1: %2 samples at %3 ms over %4 h (%5), τ from %6 s to %7 s</source>
        <translation>%1:%2 个样本,间隔 %3 ms,共 %4 h(%5),τ 从 %6 s 到 %7 s</translation>
    </message>
    <message>
        <source>Gyroscopes</source>
        <translation>陀螺仪</translation>
    </message>
    <message>
        <source>Accelerometers</source>
        <translation>加速度计</translation>
    </message>
    <message>
        <source>%1 %2 (SI); the largest term for τ from %3 s to %4 s</source>
        <translation>%1 %2(SI);在 τ 从 %3 s 到 %4 s 时为最大项</translation>
    </message>
    <message>
        <source>; %1 m/s/√h</source>
        <translation>;%1 m/s/√h</translation>
    </message>
    <message>
        <source>not seen (&lt; %1 %2)</source>
        <translation>未观测到(&lt; %1 %2)</translation>
    </message>
    <message>
        <source>not seen</source>
        <translation>未观测到</translation>
    </message>
    <message>
        <source>: </source>
        <translation>:</translation>
    </message>
    <message>
        <source>No warnings: the log looks static, without gaps or clock jumps.</source>
        <translation>无警告:日志为静态,无数据缺口和时钟跳变。</translation>
    </message>
    <message>
        <source>Not used: %1</source>
        <translation>未使用:%1</translation>
    </message>
    <message numerus="yes">
        <source>%n scenario key(s) set from the fit (Edit &gt; Undo takes them back).</source>
        <translation><numerusform>已按拟合结果设置 %n 个场景参数(编辑 &gt; 撤销可恢复)。</numerusform></translation>
    </message>
</context>
<context>
    <name>starcal::gui::ObservabilityPanel</name>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Predicted σ</source>
        <translation>预测 σ</translation>
    </message>
    <message>
        <source>Degree</source>
        <translation>可观测度</translation>
    </message>
    <message>
        <source>&lt;b&gt;Predicted final σ&lt;/b&gt; (covariance only)</source>
        <translation>&lt;b&gt;预测最终 σ&lt;/b&gt;(仅协方差)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Plan checks&lt;/b&gt;</source>
        <translation>&lt;b&gt;方案检查&lt;/b&gt;</translation>
    </message>
    <message>
        <source>No analysis yet.</source>
        <translation>尚无分析。</translation>
    </message>
    <message>
        <source>Analysing the plan…</source>
        <translation>正在分析方案…</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;Observability: %1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;可观测性:%1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>No findings.</source>
        <translation>无问题。</translation>
    </message>
    <message>
        <source>Rank %1 of 15 at the end of the plan (%2 s), %3 weak direction(s).</source>
        <translation>方案结束时 (%2 秒) 秩为 %1 / 15,弱可观方向 %3 个。</translation>
    </message>
    <message>
        <source>Target σ</source>
        <translation>目标 σ</translation>
    </message>
    <message>
        <source>Meets</source>
        <translation>是否满足</translation>
    </message>
    <message>
        <source>What-if σ</source>
        <translation>假设 σ</translation>
    </message>
    <message>
        <source>Your 1σ target for the state (double click to edit, empty = none); kept in the scenario</source>
        <translation>该状态的 1σ 目标(双击编辑,留空 = 无);保存在场景中</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;Target of %1: expected a 1σ value ≥ 0 in %2, got “%3”&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;%1 的目标:应为以 %2 为单位、≥ 0 的 1σ 值,实际为“%3”&lt;/span&gt;</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>无</translation>
    </message>
    <message>
        <source>without the selected segment</source>
        <translation>去掉所选段</translation>
    </message>
    <message>
        <source>the saved version</source>
        <translation>已保存的版本</translation>
    </message>
    <message>
        <source>a plan file…</source>
        <translation>计划文件…</translation>
    </message>
    <message>
        <source>What the What-if σ column shows</source>
        <translation>“假设 σ”列显示的内容</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Segment</source>
        <translation>段</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>时长</translation>
    </message>
    <message>
        <source>Without it</source>
        <translation>去掉后</translation>
    </message>
    <message>
        <source>The state whose predicted final σ grows most when the segment is left out (ε, ∇, α), and by how much</source>
        <translation>去掉该段时预测最终 σ 增长最多的状态(ε、∇、α)及其倍数</translation>
    </message>
    <message>
        <source>Compare with a plan</source>
        <translation>与计划比较</translation>
    </message>
    <message>
        <source>Plans and scenarios (*.json);;All files (*)</source>
        <translation>计划和场景 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;%1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;%1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>The scenario has not been saved yet: nothing to compare with.</source>
        <translation>场景尚未保存:没有可比较的对象。</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;What-if: %1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;假设分析:%1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;What-if&lt;/b&gt;: compare with</source>
        <translation>&lt;b&gt;假设分析&lt;/b&gt;:比较对象</translation>
    </message>
    <message>
        <source>Your target (double click to edit, empty = none)</source>
        <translation>您的目标(双击编辑,留空 = 无)</translation>
    </message>
    <message>
        <source>From the tolerance: U = 2σ ≤ %1″ (double click to set a target of its own)</source>
        <translation>来自容差:U = 2σ ≤ %1″(双击可单独设定目标)</translation>
    </message>
    <message>
        <source>No target (double click to set one)</source>
        <translation>无目标(双击设定)</translation>
    </message>
    <message>
        <source>✓ yes</source>
        <translation>✓ 是</translation>
    </message>
    <message>
        <source>✗ %1× over</source>
        <translation>✗ 超出 %1 倍</translation>
    </message>
    <message>
        <source>The scenario has not been saved yet</source>
        <translation>场景尚未保存</translation>
    </message>
    <message>
        <source>Predicting the plan without each segment…</source>
        <translation>正在预测去掉各段后的计划…</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>not a plan: %1</source>
        <translation>不是有效计划:%1</translation>
    </message>
    <message>
        <source>%1 σ ×%2</source>
        <translation>%1 σ ×%2</translation>
    </message>
    <message numerus="yes">
        <source>, misses %n target(s)</source>
        <translation><numerusform>,有 %n 个目标未达到</numerusform></translation>
    </message>
    <message>
        <source>σ without seg. %1</source>
        <translation>σ 去掉第 %1 段</translation>
    </message>
    <message>
        <source>Without segment %1 the plan is %2 s shorter (%3 s).</source>
        <translation>去掉第 %1 段后计划缩短 %2 s(%3 s)。</translation>
    </message>
    <message>
        <source>Without segment %1: %2</source>
        <translation>去掉第 %1 段:%2</translation>
    </message>
    <message>
        <source>σ saved version</source>
        <translation>σ 已保存版本</translation>
    </message>
    <message>
        <source>σ %1</source>
        <translation>σ %1</translation>
    </message>
    <message>
        <source>%1: %2 s, this plan %3 s.</source>
        <translation>%1:%2 s,本计划 %3 s。</translation>
    </message>
    <message>
        <source>Predicting the other plan…</source>
        <translation>正在预测另一个计划…</translation>
    </message>
    <message>
        <source>Select a segment to see every state without it; red: the plan loses most without the segment.</source>
        <translation>选择一段以查看去掉它后各状态的 σ;红色:去掉该段损失最大。</translation>
    </message>
    <message>
        <source>%1 (×%2)</source>
        <translation>%1(×%2)</translation>
    </message>
    <message>
        <source>Without this cause: %1 %2 → %3 %4 (×%5)</source>
        <translation>去掉此原因:%1 %2 → %3 %4(×%5)</translation>
    </message>
</context>
<context>
    <name>starcal::gui::ObservabilityPlot</name>
    <message>
        <source>All states</source>
        <translation>全部状态</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>显示:</translation>
    </message>
    <message>
        <source>Predicted observability degree</source>
        <translation>预测可观测度</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>时间 [s]</translation>
    </message>
    <message>
        <source>degree √(P0/P) [-]</source>
        <translation>可观测度 √(P0/P) [-]</translation>
    </message>
</context>
<context>
    <name>starcal::gui::PlanEditor</name>
    <message>
        <source>+ Hold</source>
        <translation>+ 静止</translation>
    </message>
    <message>
        <source>Add a hold after the selected segment</source>
        <translation>在所选段后添加静止段</translation>
    </message>
    <message>
        <source>+ Rotate</source>
        <translation>+ 转动</translation>
    </message>
    <message>
        <source>Add a rotation about a body axis</source>
        <translation>添加绕体轴的转动</translation>
    </message>
    <message>
        <source>+ Rotate to</source>
        <translation>+ 转至</translation>
    </message>
    <message>
        <source>Add a slew to a target attitude</source>
        <translation>添加转至目标姿态</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>复制</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>上移</translation>
    </message>
    <message>
        <source>Move the selected segment up</source>
        <translation>将所选段上移</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>下移</translation>
    </message>
    <message>
        <source>Move the selected segment down</source>
        <translation>将所选段下移</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>撤销</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>重做</translation>
    </message>
    <message>
        <source>Initial attitude:</source>
        <translation>初始姿态:</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>俯仰</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>横滚</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>航向</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;Refused: %1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;已拒绝:%1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;Invalid plan: %1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;方案无效:%1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>+ Point at</source>
        <translation>+ 指向星</translation>
    </message>
    <message>
        <source>Add a slew that puts the boresight on a catalogue star (needs the site, epoch and catalogue)</source>
        <translation>添加一次转动,使视轴对准星表中的恒星(需要站点、历元和星表)</translation>
    </message>
    <message numerus="yes">
        <source>Valid plan: %n segment(s), %1 s.</source>
        <translation><numerusform>有效计划:%n 段,%1 秒。</numerusform></translation>
    </message>
    <message>
        <source>Error:</source>
        <translation>错误:</translation>
    </message>
    <message>
        <source>Warning:</source>
        <translation>警告:</translation>
    </message>
    <message numerus="yes">
        <source>Plan: %n segment(s), %1 s.</source>
        <translation><numerusform>计划:%n 段,%1 秒。</numerusform></translation>
    </message>
</context>
<context>
    <name>starcal::gui::PlanModel</name>
    <message>
        <source>hold</source>
        <translation>静止</translation>
    </message>
    <message>
        <source>rotate</source>
        <translation>转动</translation>
    </message>
    <message>
        <source>rotate to</source>
        <translation>转至</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>轴</translation>
    </message>
    <message>
        <source>Rate [°/s]</source>
        <translation>角速度 [°/s]</translation>
    </message>
    <message>
        <source>Duration [s]</source>
        <translation>时长 [s]</translation>
    </message>
    <message>
        <source>Angle [°]</source>
        <translation>角度 [°]</translation>
    </message>
    <message>
        <source>Until [s]</source>
        <translation>直到 [s]</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>标签</translation>
    </message>
    <message>
        <source>Start [s]</source>
        <translation>开始 [s]</translation>
    </message>
    <message>
        <source>End [s]</source>
        <translation>结束 [s]</translation>
    </message>
    <message>
        <source>End attitude p, r, y [°]</source>
        <translation>结束姿态 俯仰, 横滚, 航向 [°]</translation>
    </message>
    <message>
        <source>max %1</source>
        <translation>最大 %1</translation>
    </message>
    <message>
        <source>computed from the plan</source>
        <translation>由方案计算</translation>
    </message>
    <message>
        <source>Change segment type</source>
        <translation>修改段类型</translation>
    </message>
    <message>
        <source>axis: expected x, y or z</source>
        <translation>轴:应为 x、y 或 z</translation>
    </message>
    <message>
        <source>Change axis</source>
        <translation>修改轴</translation>
    </message>
    <message>
        <source>max</source>
        <translation>最大</translation>
    </message>
    <message>
        <source>rate: expected a number in deg/s</source>
        <translation>角速度:应为数值(度/秒)</translation>
    </message>
    <message>
        <source>rate: expected a non-zero rate in deg/s</source>
        <translation>角速度:应为非零值(度/秒)</translation>
    </message>
    <message>
        <source>max rate: expected a positive rate in deg/s</source>
        <translation>最大角速度:应为正值(度/秒)</translation>
    </message>
    <message>
        <source>Change rate</source>
        <translation>修改角速度</translation>
    </message>
    <message>
        <source>duration: expected a positive number of seconds</source>
        <translation>时长:应为正的秒数</translation>
    </message>
    <message>
        <source>Change duration</source>
        <translation>修改时长</translation>
    </message>
    <message>
        <source>angle: expected a non-zero angle in deg</source>
        <translation>角度:应为非零角度(度)</translation>
    </message>
    <message>
        <source>Change angle</source>
        <translation>修改角度</translation>
    </message>
    <message>
        <source>until: expected an end time in s</source>
        <translation>直到:应为结束时间(秒)</translation>
    </message>
    <message>
        <source>Change end time</source>
        <translation>修改结束时间</translation>
    </message>
    <message>
        <source>Change label</source>
        <translation>修改标签</translation>
    </message>
    <message>
        <source>attitude: expected pitch, roll, yaw in deg</source>
        <translation>姿态:应为 俯仰, 横滚, 航向(度)</translation>
    </message>
    <message>
        <source>Change target attitude</source>
        <translation>修改目标姿态</translation>
    </message>
    <message>
        <source>Add segment</source>
        <translation>添加段</translation>
    </message>
    <message>
        <source>Duplicate segment</source>
        <translation>复制段</translation>
    </message>
    <message>
        <source>Remove segment</source>
        <translation>删除段</translation>
    </message>
    <message>
        <source>Move segment up</source>
        <translation>上移段</translation>
    </message>
    <message>
        <source>Move segment down</source>
        <translation>下移段</translation>
    </message>
    <message>
        <source>Change initial attitude</source>
        <translation>修改初始姿态</translation>
    </message>
    <message>
        <source>point at</source>
        <translation>指向</translation>
    </message>
    <message>
        <source>→ star %1</source>
        <translation>→ 星 %1</translation>
    </message>
    <message>
        <source>Boresight on a catalogue star: type its id or name (HR7001, Vega), optionally ", roll 30" for a turn about the boresight in deg</source>
        <translation>视轴对准星表恒星:输入编号或名称(HR7001、Vega),可选 ", roll 30" 表示绕视轴转动的角度(°)</translation>
    </message>
    <message>
        <source>→ star %1, roll %2°</source>
        <translation>→ 恒星 %1,滚转 %2°</translation>
    </message>
    <message>
        <source>type: expected hold, rotate, rotate_to or point_at</source>
        <translation>类型:应为 hold、rotate、rotate_to 或 point_at</translation>
    </message>
    <message>
        <source>star: expected a catalogue id or name such as HR7001, optionally ", roll 30"</source>
        <translation>恒星:应为星表编号或名称,如 HR7001,可选 ", roll 30"</translation>
    </message>
    <message>
        <source>roll: expected an angle in deg after the star</source>
        <translation>滚转:恒星之后应为角度(°)</translation>
    </message>
    <message>
        <source>Change target star</source>
        <translation>更改目标恒星</translation>
    </message>
    <message>
        <source>row %1</source>
        <translation>第 %1 行</translation>
    </message>
</context>
<context>
    <name>starcal::gui::PlanTimeline</name>
    <message>
        <source>time [s]</source>
        <translation>时间 [s]</translation>
    </message>
    <message>
        <source>attitude [°]</source>
        <translation>姿态 [°]</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>俯仰</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>横滚</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>航向</translation>
    </message>
</context>
<context>
    <name>starcal::gui::ProcedurePanel</name>
    <message>
        <source>&lt;b&gt;Step checks&lt;/b&gt; (from the gyros)</source>
        <translation>&lt;b&gt;步骤检查&lt;/b&gt;(基于陀螺)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Observability now&lt;/b&gt;</source>
        <translation>&lt;b&gt;当前可观测性&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Messages&lt;/b&gt;</source>
        <translation>&lt;b&gt;消息&lt;/b&gt;</translation>
    </message>
    <message>
        <source>No live session</source>
        <translation>无实时会话</translation>
    </message>
    <message>
        <source>Start a replay or a live session to be guided through the plan.</source>
        <translation>开始回放或实时会话,按方案逐步指导。</translation>
    </message>
    <message>
        <source>No guidance (the plan has no steps)</source>
        <translation>无指导(方案没有步骤)</translation>
    </message>
    <message>
        <source>Waiting for data: %1 steps</source>
        <translation>等待数据:共 %1 步</translation>
    </message>
    <message>
        <source>Step %1 of %2: plan complete</source>
        <translation>第 %1 / %2 步:方案完成</translation>
    </message>
    <message>
        <source>Plan done: hold still</source>
        <translation>方案完成:保持静止</translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <translation>第 %1 / %2 步</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>Next: end of the plan</source>
        <translation>下一步:方案结束</translation>
    </message>
    <message>
        <source>Next: %1</source>
        <translation>下一步:%1</translation>
    </message>
    <message>
        <source>All bias and installation states are observable.</source>
        <translation>所有零偏与安装误差状态均可观测。</translation>
    </message>
    <message>
        <source>hold still for %1 s</source>
        <translation>保持静止 %1 秒</translation>
    </message>
    <message>
        <source>heading</source>
        <translation>航向</translation>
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
        <source>the plan axis</source>
        <translation>计划的转轴</translation>
    </message>
    <message>
        <source>%1 %2 deg</source>
        <translation>%1 %2°</translation>
    </message>
    <message>
        <source>rotate %1 at %2 deg/s now</source>
        <translation>现在以 %2°/s 转动:%1</translation>
    </message>
    <message>
        <source>turn to pitch %1, roll %2, heading %3 deg at up to %4 deg/s now</source>
        <translation>现在以不超过 %4°/s 转至俯仰 %1°、横滚 %2°、航向 %3°</translation>
    </message>
    <message>
        <source>step %1 (hold): %2 deg turned</source>
        <translation>第 %1 步(静止):转动了 %2°</translation>
    </message>
    <message>
        <source> - WARNING: the IMU moved during a hold (limit %1 deg)</source>
        <translation> - 警告:静止期间 IMU 发生了转动(限值 %1°)</translation>
    </message>
    <message>
        <source>step %1 (rotation): %2 deg, axis error %3 deg, peak %4 deg/s</source>
        <translation>第 %1 步(转动):%2°,转轴误差 %3°,峰值 %4°/s</translation>
    </message>
    <message>
        <source>angle %1 deg instead of %2 deg</source>
        <translation>转角 %1°,应为 %2°</translation>
    </message>
    <message>
        <source>axis off by %1 deg (or the wrong sense)</source>
        <translation>转轴偏差 %1°(或方向相反)</translation>
    </message>
    <message>
        <source>peak rate %1 deg/s instead of %2 deg/s</source>
        <translation>峰值角速度 %1°/s,应为 %2°/s</translation>
    </message>
    <message>
        <source> - WARNING: not done as planned: %1</source>
        <translation> - 警告:未按计划完成:%1</translation>
    </message>
    <message>
        <source>%1 observable (sigma reduced %2-fold)</source>
        <translation>%1 可观(σ 减小为 1/%2)</translation>
    </message>
    <message>
        <source>rotate about a second axis</source>
        <translation>请绕第二个轴转动</translation>
    </message>
    <message>
        <source>wait for more star frames</source>
        <translation>请等待更多星图帧</translation>
    </message>
    <message>
        <source>hold still longer, then rotate heading</source>
        <translation>请再静止一段时间,然后转动航向</translation>
    </message>
    <message>
        <source>tilt (roll) the IMU to separate it from the attitude error</source>
        <translation>请使 IMU 倾斜(横滚),以与姿态误差分离</translation>
    </message>
    <message>
        <source>keep the session running</source>
        <translation>请继续运行会话</translation>
    </message>
    <message>
        <source>%1 not observable yet: %2</source>
        <translation>%1 尚不可观:%2</translation>
    </message>
    <message>
        <source>hold still</source>
        <translation>保持静止</translation>
    </message>
    <message>
        <source>turn to pitch %1, roll %2, heading %3 deg</source>
        <translation>转至俯仰 %1°、横滚 %2°、航向 %3°</translation>
    </message>
    <message>
        <source>step %1: unexpected turn of %2 deg about body (%3, %4, %5), peak %6 deg/s</source>
        <translation>第 %1 步:绕载体轴 (%3, %4, %5) 意外转动 %2°,峰值 %6°/s</translation>
    </message>
    <message>
        <source> - WARNING: it matches no step of the plan; expected: %1</source>
        <translation> - 警告:与计划中任何一步都不符;应为:%1</translation>
    </message>
    <message>
        <source>step %1 (hold): skipped (the turn seen matches step %2)</source>
        <translation>第 %1 步(静止):已跳过(观测到的转动与第 %2 步相符)</translation>
    </message>
    <message>
        <source>step %1 (rotation): not seen</source>
        <translation>第 %1 步(转动):未观测到</translation>
    </message>
    <message>
        <source> - WARNING: skipped: expected %1; the turn seen (%2 deg) matches step %3</source>
        <translation> - 警告:已跳过:应为 %1;观测到的转动(%2°)与第 %3 步相符</translation>
    </message>
    <message>
        <source>, started on time</source>
        <translation>,按时开始</translation>
    </message>
    <message>
        <source>, started %1 s late</source>
        <translation>,晚 %1 s 开始</translation>
    </message>
    <message>
        <source>, started %1 s early</source>
        <translation>,早 %1 s 开始</translation>
    </message>
    <message>
        <source> (now pitch %1, roll %2, heading %3 deg: heading %4 deg to go)</source>
        <translation>(当前俯仰 %1°、横滚 %2°、航向 %3°:航向还需转动 %4°)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Next best maneuver&lt;/b&gt; (from the covariance now)</source>
        <translation>&lt;b&gt;下一步最佳机动&lt;/b&gt;(依据当前协方差)</translation>
    </message>
    <message>
        <source>None yet: it follows the session's covariance, every %1 s of session time.</source>
        <translation>暂无:依据会话的协方差计算,每 %1 s 会话时间更新一次。</translation>
    </message>
    <message>
        <source>At %1 s: turn %2 %3 deg at %4 deg/s, then hold %5 s.</source>
        <translation>%1 s 时:以 %4°/s 绕 %2 转动 %3°,然后静止 %5 s。</translation>
    </message>
    <message>
        <source>Predicted worst %1 sigma / initial sigma: %2 now, %3 after it (following the plan: %4, holding: %5).</source>
        <translation>预测最差的 %1 σ/初始 σ:当前 %2,机动后 %3(按计划:%4,保持静止:%5)。</translation>
    </message>
    <message>
        <source>No turn beats holding now: keep to the plan.</source>
        <translation>目前没有优于保持静止的转动:请按计划进行。</translation>
    </message>
    <message>
        <source>Checked against the plan: the prediction after it is at least as good as following the plan.</source>
        <translation>已与计划核对:机动后的预测不劣于按计划进行。</translation>
    </message>
    <message>
        <source>Following the plan does better over the same time: keep to the plan.</source>
        <translation>在相同时间内按计划进行效果更好:请按计划进行。</translation>
    </message>
    <message>
        <source>Table limits: axes %1, at most %2 deg/s.</source>
        <translation>转台限制:转轴 %1,最大 %2°/s。</translation>
    </message>
</context>
<context>
    <name>starcal::gui::ResultBanner</name>
    <message>
        <source>running…</source>
        <translation>运行中…</translation>
    </message>
    <message>
        <source>no result</source>
        <translation>无结果</translation>
    </message>
    <message>
        <source>The result appears when the run ends.</source>
        <translation>运行结束后显示结果。</translation>
    </message>
    <message>
        <source>Start a run (F5) to calibrate.</source>
        <translation>开始运行(F5)进行标定。</translation>
    </message>
    <message>
        <source>   (U, k = 2)</source>
        <translation>   (U,k = 2)</translation>
    </message>
    <message>
        <source>   (U, k = 2, uncertainty budget)</source>
        <translation>   (U,k = 2,不确定度评定)</translation>
    </message>
    <message>
        <source>Also: %1</source>
        <translation>另外:%1</translation>
    </message>
</context>
<context>
    <name>starcal::gui::RunPanel</name>
    <message>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>尽可能快</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>数据源</translation>
    </message>
    <message>
        <source>simulation</source>
        <translation>仿真</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>&lt; 1 s</source>
        <translation>&lt; 1 秒</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>已暂停</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>%p % — t = %1 / %2 s, time left %3</source>
        <translation>%p % — t = %1 / %2 秒,剩余 %3</translation>
    </message>
</context>
<context>
    <name>starcal::gui::ScenarioForm</name>
    <message>
        <source>General</source>
        <translation>常规</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Epoch (UTC)</source>
        <translation>历元 (UTC)</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <source>fixed (the stated errors)</source>
        <translation>固定(给定误差)</translation>
    </message>
    <message>
        <source>drawn per run from N(0, stated²)</source>
        <translation>每次从 N(0, 给定值²) 抽取</translation>
    </message>
    <message>
        <source>Truth</source>
        <translation>真值</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>站点</translation>
    </message>
    <message>
        <source>Longitude</source>
        <translation>经度</translation>
    </message>
    <message>
        <source>east positive</source>
        <translation>东经为正</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>纬度</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>高度</translation>
    </message>
    <message>
        <source>above the ellipsoid</source>
        <translation>椭球面以上</translation>
    </message>
    <message>
        <source>IMU</source>
        <translation>惯性测量单元</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>频率</translation>
    </message>
    <message>
        <source>Gyro bias ε</source>
        <translation>陀螺零偏 ε</translation>
    </message>
    <message>
        <source>Gyro ARW</source>
        <translation>陀螺角度随机游走</translation>
    </message>
    <message>
        <source>Accel bias ∇</source>
        <translation>加速度计零偏 ∇</translation>
    </message>
    <message>
        <source>Accel VRW</source>
        <translation>加速度计速度随机游走</translation>
    </message>
    <message>
        <source>Star sensor</source>
        <translation>星敏感器</translation>
    </message>
    <message>
        <source>Field width</source>
        <translation>视场宽度</translation>
    </message>
    <message>
        <source>Field height</source>
        <translation>视场高度</translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation>帧率</translation>
    </message>
    <message>
        <source>New star every</source>
        <translation>换星间隔</translation>
    </message>
    <message>
        <source>Installation α</source>
        <translation>安装误差 α</translation>
    </message>
    <message>
        <source>Noise x (3σ)</source>
        <translation>噪声 x (3σ)</translation>
    </message>
    <message>
        <source>Noise y (3σ)</source>
        <translation>噪声 y (3σ)</translation>
    </message>
    <message>
        <source>synthetic (random in the field)</source>
        <translation>合成(视场内随机)</translation>
    </message>
    <message>
        <source>boresight (near the centre)</source>
        <translation>视轴附近</translation>
    </message>
    <message>
        <source>catalogue stars</source>
        <translation>星表恒星</translation>
    </message>
    <message>
        <source>Stars</source>
        <translation>星点</translation>
    </message>
    <message>
        <source>Boresight radius</source>
        <translation>视轴半径</translation>
    </message>
    <message>
        <source>Stars per frame</source>
        <translation>每帧星数</translation>
    </message>
    <message>
        <source>Catalogue file</source>
        <translation>星表文件</translation>
    </message>
    <message>
        <source>Magnitude limit</source>
        <translation>极限星等</translation>
    </message>
    <message>
        <source>mag</source>
        <translation>等</translation>
    </message>
    <message>
        <source>Initial misalignment and references</source>
        <translation>初始失准角与参考</translation>
    </message>
    <message>
        <source>Misalignment φ</source>
        <translation>失准角 φ</translation>
    </message>
    <message>
        <source>Zero-velocity interval</source>
        <translation>零速间隔</translation>
    </message>
    <message>
        <source>Zero-velocity σ</source>
        <translation>零速 σ</translation>
    </message>
    <message>
        <source>Filter</source>
        <translation>滤波器</translation>
    </message>
    <message>
        <source>relinearized (exact installation)</source>
        <translation>重线性化(精确安装矩阵)</translation>
    </message>
    <message>
        <source>paper linear (eqs. 8-10)</source>
        <translation>论文线性模型(式 8-10)</translation>
    </message>
    <message>
        <source>Star model</source>
        <translation>星观测模型</translation>
    </message>
    <message>
        <source>printed sign of M1</source>
        <translation>采用论文印刷的 M1 符号</translation>
    </message>
    <message>
        <source>Covariance interval</source>
        <translation>协方差间隔</translation>
    </message>
    <message>
        <source>Innovation gate</source>
        <translation>新息门限</translation>
    </message>
    <message>
        <source>χ² (0 = off)</source>
        <translation>χ²(0 = 关闭)</translation>
    </message>
    <message>
        <source>also run the least-squares α baseline</source>
        <translation>同时计算最小二乘 α 基准</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>已拒绝:%1</translation>
    </message>
    <message>
        <source>Checked: use these values. Unchecked: %1 (shown greyed).</source>
        <translation>勾选:使用这些值。不勾选:%1(灰色显示)。</translation>
    </message>
    <message>
        <source>(choose a preset to start from)</source>
        <translation>(选择一个预设作为起点)</translation>
    </message>
    <message>
        <source>Replaces the whole scenario and plan with a built-in preset</source>
        <translation>用内置预设替换整个场景和计划</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>预设</translation>
    </message>
    <message>
        <source>matched to the stated errors</source>
        <translation>与给定误差匹配</translation>
    </message>
    <message>
        <source>P0 σ φ</source>
        <translation>P0 σ φ</translation>
    </message>
    <message>
        <source>P0 σ δV</source>
        <translation>P0 σ δV</translation>
    </message>
    <message>
        <source>P0 σ ε</source>
        <translation>P0 σ ε</translation>
    </message>
    <message>
        <source>P0 σ ∇</source>
        <translation>P0 σ ∇</translation>
    </message>
    <message>
        <source>P0 σ α</source>
        <translation>P0 σ α</translation>
    </message>
    <message>
        <source>the simulated noise</source>
        <translation>仿真噪声</translation>
    </message>
    <message>
        <source>Q: gyro ARW</source>
        <translation>Q:陀螺角度随机游走</translation>
    </message>
    <message>
        <source>Q: accel VRW</source>
        <translation>Q:加速度计速度随机游走</translation>
    </message>
    <message>
        <source>R: star noise (3σ)</source>
        <translation>R:星点噪声(3σ)</translation>
    </message>
    <message>
        <source>the sensor noise of each axis</source>
        <translation>各轴的敏感器噪声</translation>
    </message>
    <message>
        <source>Sky (catalogue stars, point_at)</source>
        <translation>天空(星表恒星、point_at)</translation>
    </message>
    <message>
        <source>Elevation mask</source>
        <translation>高度角截止</translation>
    </message>
    <message>
        <source>stars below are not seen</source>
        <translation>低于此高度的恒星不可见</translation>
    </message>
    <message>
        <source>Sun exclusion</source>
        <translation>太阳规避角</translation>
    </message>
    <message>
        <source>minimum star-Sun angle</source>
        <translation>恒星与太阳的最小夹角</translation>
    </message>
    <message>
        <source>Moon exclusion</source>
        <translation>月球规避角</translation>
    </message>
    <message>
        <source>minimum star-Moon angle</source>
        <translation>恒星与月球的最小夹角</translation>
    </message>
    <message>
        <source>Sun below</source>
        <translation>太阳低于</translation>
    </message>
    <message>
        <source>the sensor also sees by day</source>
        <translation>白天也能观星</translation>
    </message>
    <message>
        <source>Pressure</source>
        <translation>气压</translation>
    </message>
    <message>
        <source>0 = no refraction</source>
        <translation>0 = 不计大气折射</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <source>Relative humidity</source>
        <translation>相对湿度</translation>
    </message>
    <message>
        <source>(0-1)</source>
        <translation>(0-1)</translation>
    </message>
    <message>
        <source>Wavelength</source>
        <translation>波长</translation>
    </message>
    <message>
        <source>UT1 − UTC</source>
        <translation>UT1 − UTC</translation>
    </message>
    <message>
        <source>ignored with an EOP file</source>
        <translation>有 EOP 文件时忽略</translation>
    </message>
    <message>
        <source>Polar motion xp</source>
        <translation>极移 xp</translation>
    </message>
    <message>
        <source>Polar motion yp</source>
        <translation>极移 yp</translation>
    </message>
    <message>
        <source>IERS finals2000A file (optional)</source>
        <translation>IERS finals2000A 文件(可选)</translation>
    </message>
    <message>
        <source>EOP file</source>
        <translation>EOP 文件</translation>
    </message>
    <message>
        <source>ERFA refresh</source>
        <translation>ERFA 刷新间隔</translation>
    </message>
    <message>
        <source>simulated time between full ERFA contexts</source>
        <translation>两次完整 ERFA 上下文之间的仿真时间</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>判定</translation>
    </message>
    <message>
        <source>α tolerance U (k = 2)</source>
        <translation>α 容差 U(k = 2)</translation>
    </message>
    <message>
        <source>α has converged when its expanded uncertainty U = 2σ is at most this on every axis</source>
        <translation>当各轴扩展不确定度 U = 2σ 均不大于此值时,α 视为已收敛</translation>
    </message>
    <message>
        <source>Gyro bias instability</source>
        <translation>陀螺零偏不稳定性</translation>
    </message>
    <message>
        <source>Gyro rate random walk</source>
        <translation>陀螺速率随机游走</translation>
    </message>
    <message>
        <source>Accel bias instability</source>
        <translation>加速度计零偏不稳定性</translation>
    </message>
    <message>
        <source>Accel bias random walk</source>
        <translation>加速度计零偏随机游走</translation>
    </message>
    <message>
        <source>Bias instability τ from</source>
        <translation>零偏不稳定性 τ 自</translation>
    </message>
    <message>
        <source>shortest correlation time of the simulated bias instability</source>
        <translation>仿真零偏不稳定性的最短相关时间</translation>
    </message>
    <message>
        <source>Bias instability τ to</source>
        <translation>零偏不稳定性 τ 至</translation>
    </message>
    <message>
        <source>longest correlation time of the simulated bias instability</source>
        <translation>仿真零偏不稳定性的最长相关时间</translation>
    </message>
</context>
<context>
    <name>starcal::gui::SessionWorker</name>
    <message>
        <source>simulation (seed %1)</source>
        <translation>仿真(种子 %1)</translation>
    </message>
    <message>
        <source>stopped by the operator</source>
        <translation>操作员已停止</translation>
    </message>
    <message>
        <source>end of the plan</source>
        <translation>计划结束</translation>
    </message>
    <message>
        <source>end of the recording (it ends in a partial record)</source>
        <translation>记录结束(末尾为不完整记录)</translation>
    </message>
    <message>
        <source>end of the recording</source>
        <translation>记录结束</translation>
    </message>
    <message>
        <source>session stopped: %1</source>
        <translation>会话已停止:%1</translation>
    </message>
    <message>
        <source>no data for the idle time</source>
        <translation>空闲时间内无数据</translation>
    </message>
</context>
<context>
    <name>starcal::gui::SkyPanel</name>
    <message>
        <source>Dwell</source>
        <translation>驻留</translation>
    </message>
    <message>
        <source>Star</source>
        <translation>星</translation>
    </message>
    <message>
        <source>V [mag]</source>
        <translation>V [星等]</translation>
    </message>
    <message>
        <source>Off boresight [°]</source>
        <translation>偏离视轴 [°]</translation>
    </message>
    <message>
        <source>In view [%]</source>
        <translation>可见 [%]</translation>
    </message>
    <message>
        <source>Sun</source>
        <translation>太阳</translation>
    </message>
    <message>
        <source>Moon</source>
        <translation>月亮</translation>
    </message>
    <message>
        <source>%1 at %2, %3 stars to V %4 above %5°</source>
        <translation>%1,%2,%3 颗亮于 V %4 且高于 %5° 的星</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>This scenario simulates synthetic stars; shown here is the real sky it would see with the bundled catalogue. </source>
        <translation>此场景使用合成星点;这里显示的是使用内置星表时它将看到的真实天空。</translation>
    </message>
    <message>
        <source>Suggestion: </source>
        <translation>建议:</translation>
    </message>
    <message>
        <source>Sky not available: %1</source>
        <translation>天空不可用:%1</translation>
    </message>
</context>
<context>
    <name>starcal::gui::SourceSelector</name>
    <message>
        <source>Simulation</source>
        <translation>仿真</translation>
    </message>
    <message>
        <source>Replay of a recording</source>
        <translation>回放记录</translation>
    </message>
    <message>
        <source>Live link</source>
        <translation>实时链路</translation>
    </message>
    <message>
        <source>recording.scr</source>
        <translation>recording.scr</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>回放记录</translation>
    </message>
    <message>
        <source>StarCal recordings (*.scr);;All files (*)</source>
        <translation>StarCal 记录 (*.scr);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Device log…</source>
        <translation>设备日志…</translation>
    </message>
    <message>
        <source>What the Start button runs: the scenario's simulation, a recorded session (.scr), a device on the link set in the Link dock, or an IMU log and a star log from files</source>
        <translation>“开始”按钮运行的内容:场景的仿真、录制的会话(.scr)、“链路”面板所设链路上的设备,或文件中的 IMU 日志与星敏感器日志</translation>
    </message>
    <message>
        <source>Logs…</source>
        <translation>日志…</translation>
    </message>
    <message>
        <source>Device logs</source>
        <translation>设备日志</translation>
    </message>
    <message>
        <source>An IMU log and a star log (stars, unidentified spots or tracker attitudes) as text tables (docs/formats.md, "Device logs"), with optional clock pairs. They are imported into a recording, which then runs like a replay.</source>
        <translation>IMU 日志与星敏感器日志(星、未识别光点或星敏感器姿态),均为文本表格(docs/formats.md,“Device logs”),时钟对可选。它们先导入为录制文件,再像回放一样运行。</translation>
    </message>
    <message>
        <source>Logs (*.txt *.csv *.log *.dat);;All files (*)</source>
        <translation>日志 (*.txt *.csv *.log *.dat);;所有文件 (*)</translation>
    </message>
    <message>
        <source>IMU log</source>
        <translation>IMU 日志</translation>
    </message>
    <message>
        <source>imu.txt</source>
        <translation>imu.txt</translation>
    </message>
    <message>
        <source>Star log</source>
        <translation>星敏感器日志</translation>
    </message>
    <message>
        <source>stars.txt (stars, spots or attitudes)</source>
        <translation>stars.txt(星、光点或姿态)</translation>
    </message>
    <message>
        <source>Clock pairs</source>
        <translation>时钟对</translation>
    </message>
    <message>
        <source>optional</source>
        <translation>可选</translation>
    </message>
    <message>
        <source>auto: the file's header line, else a 7-column KF-GINS or PSINS file</source>
        <translation>auto:按文件表头,否则为 7 列的 KF-GINS 或 PSINS 文件</translation>
    </message>
    <message>
        <source>IMU format</source>
        <translation>IMU 格式</translation>
    </message>
    <message>
        <source>the layout's own (KF-GINS: frd)</source>
        <translation>按布局自身(KF-GINS:frd)</translation>
    </message>
    <message>
        <source>From the IMU's axes to StarCal's m (right-forward-up): rfu, frd, ned, flu, a signed permutation such as y,x,-z, or nine numbers</source>
        <translation>从 IMU 自身轴到 StarCal 的 m 系(右-前-上):rfu、frd、ned、flu、带符号的置换(如 y,x,-z)或九个数</translation>
    </message>
    <message>
        <source>IMU axes</source>
        <translation>IMU 轴向</translation>
    </message>
    <message>
        <source>rfu (as the sensor frame s)</source>
        <translation>rfu(即敏感器坐标系 s)</translation>
    </message>
    <message>
        <source>From the star sensor's axes to StarCal's s, as for the IMU</source>
        <translation>从星敏感器自身轴到 StarCal 的 s 系,写法同 IMU</translation>
    </message>
    <message>
        <source>Star axes</source>
        <translation>星敏感器轴向</translation>
    </message>
    <message>
        <source>no logs chosen</source>
        <translation>未选择日志</translation>
    </message>
    <message>
        <source>IMU log %1
Star log %2
Clock pairs %3
IMU format %4, IMU axes %5, star axes %6</source>
        <translation>IMU 日志 %1
星敏感器日志 %2
时钟对 %3
IMU 格式 %4,IMU 轴向 %5,星敏感器轴向 %6</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>the layout's</source>
        <translation>按布局</translation>
    </message>
</context>
<context>
    <name>starcal::gui::StarFieldView</name>
    <message>
        <source>Star sensor field</source>
        <translation>星敏感器视场</translation>
    </message>
    <message>
        <source>s-x angle [deg]</source>
        <translation>s-x 角 [°]</translation>
    </message>
    <message>
        <source>s-y angle [deg]</source>
        <translation>s-y 角 [°]</translation>
    </message>
    <message>
        <source>current star</source>
        <translation>当前星</translation>
    </message>
</context>
<context>
    <name>starcal::gui::TimePlot</name>
    <message>
        <source>time [s]</source>
        <translation>时间 [s]</translation>
    </message>
    <message>
        <source>%1 error</source>
        <translation>%1 误差</translation>
    </message>
    <message>
        <source>±3σ %1</source>
        <translation>±3σ %1</translation>
    </message>
    <message>
        <source>%1 estimate</source>
        <translation>%1 估计</translation>
    </message>
    <message>
        <source>%1 truth</source>
        <translation>%1 真值</translation>
    </message>
    <message>
        <source>error [%1]</source>
        <translation>误差 [%1]</translation>
    </message>
    <message>
        <source>value [%1]</source>
        <translation>数值 [%1]</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 秒</translation>
    </message>
    <message>
        <source>%1 error/σ</source>
        <translation>%1 误差/σ</translation>
    </message>
    <message>
        <source>±3 (%1)</source>
        <translation>±3(%1)</translation>
    </message>
    <message>
        <source>|%1 error|</source>
        <translation>|%1 误差|</translation>
    </message>
    <message>
        <source>3σ %1</source>
        <translation>3σ %1</translation>
    </message>
    <message>
        <source>error / σ</source>
        <translation>误差 / σ</translation>
    </message>
    <message>
        <source>|error|, σ [%1]</source>
        <translation>|误差|、σ [%1]</translation>
    </message>
    <message>
        <source>estimate [%1]</source>
        <translation>估计值 [%1]</translation>
    </message>
    <message>
        <source> (truth %1)</source>
        <translation>(真值 %1)</translation>
    </message>
</context>
</TS>