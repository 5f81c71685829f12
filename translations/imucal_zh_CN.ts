<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>CalibrationExport</name>
    <message>
        <source>Kalibr / OpenVINS imu yaml (*.yaml)</source>
        <translation>Kalibr / OpenVINS IMU yaml 文件 (*.yaml)</translation>
    </message>
    <message>
        <source>imu_tk calibration files (*.calib)</source>
        <translation>imu_tk 标定文件 (*.calib)</translation>
    </message>
    <message>
        <source>mad-lab-fau/imucal Ferraris calibration (*.json)</source>
        <translation>mad-lab-fau/imucal Ferraris 标定 (*.json)</translation>
    </message>
    <message>
        <source>C header for firmware (*.h)</source>
        <translation>固件用 C 头文件 (*.h)</translation>
    </message>
</context>
<context>
    <name>headless</name>
    <message>
        <source>Run without a window.</source>
        <translation>无窗口运行。</translation>
    </message>
    <message>
        <source>The session folder to write.</source>
        <translation>要写入的会话文件夹。</translation>
    </message>
    <message>
        <source>Sensor spec (JSON); default the paper&apos;s Table 1 preset.</source>
        <translation>传感器规格（JSON）；默认为论文表 1 的预设。</translation>
    </message>
    <message>
        <source>Seed of the simulated unit.</source>
        <translation>仿真器件的随机种子。</translation>
    </message>
    <message>
        <source>Times real time; 0: as fast as possible.</source>
        <translation>相对实时的倍数；0：尽可能快。</translation>
    </message>
    <message>
        <source>step %1 of %2: %3 (%4 %)</source>
        <translation>第 %1 步，共 %2 步：%3（%4 %）</translation>
    </message>
    <message>
        <source>report: %1 (%2 pages)</source>
        <translation>报告：%1（%2 页）</translation>
    </message>
    <message>
        <source>session folder: %1</source>
        <translation>会话文件夹：%1</translation>
    </message>
    <message>
        <source>The guided IMU calibration workbench. Without options it opens its window; with --headless it runs the simulated calibration session without a window and writes the session folder with its PDF report.</source>
        <translation>IMU 标定引导工作台。不带选项时打开窗口；使用 --headless 时不开窗口运行仿真标定会话，并写出会话文件夹及其 PDF 报告。</translation>
    </message>
    <message>
        <source>Plan again from the filter&apos;s covariance after every step.</source>
        <translation>每一步之后都从滤波器的协方差重新规划。</translation>
    </message>
    <message>
        <source>usage: imucal-workbench --headless --out DIR [--spec S.json] [--seed N] [--speed X] [--replan-each-step]</source>
        <translation>用法：imucal-workbench --headless --out DIR [--spec S.json] [--seed N] [--speed X] [--replan-each-step]</translation>
    </message>
    <message>
        <source>partial result: %1</source>
        <translation>部分结果：%1</translation>
    </message>
    <message>
        <source>stopped by signal %1: the result on the samples so far follows (a second signal ends at once)</source>
        <translation>已被信号 %1 停止：随后给出基于目前样本的结果（再次发送信号将立即结束）</translation>
    </message>
</context>
<context>
    <name>imucal::SpecProblem</name>
    <message>
        <source>must be greater than 0</source>
        <translation>必须大于 0</translation>
    </message>
    <message>
        <source>must not be negative</source>
        <translation>不能为负</translation>
    </message>
    <message>
        <source>must lie between -100000 and 100000</source>
        <translation>必须在 -100000 到 100000 之间</translation>
    </message>
    <message>
        <source>must be a number</source>
        <translation>必须是数字</translation>
    </message>
    <message>
        <source>must be at least 1</source>
        <translation>必须至少为 1</translation>
    </message>
    <message>
        <source>must be at least 2 (the still detector needs 1.8 s to decide)</source>
        <translation>必须至少为 2（静止检测器需要 1.8 s 才能判定）</translation>
    </message>
    <message>
        <source>must lie between 0 and 0.9</source>
        <translation>必须在 0 到 0.9 之间</translation>
    </message>
    <message>
        <source>must be finite and shorter than 1 m</source>
        <translation>必须为有限值且短于 1 m</translation>
    </message>
    <message>
        <source>must lie between -89.99 and 89.99 (at a pole north is not defined)</source>
        <translation>必须在 -89.99 到 89.99 之间（在极点处北向没有定义）</translation>
    </message>
</context>
<context>
    <name>imucal::report::Report</name>
    <message>
        <source>Term</source>
        <translation>误差项</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>1σ</source>
        <translation>1σ</translation>
    </message>
    <message>
        <source>System</source>
        <translation>系统级</translation>
    </message>
    <message>
        <source>Difference</source>
        <translation>差值</translation>
    </message>
    <message>
        <source>Truth</source>
        <translation>真值</translation>
    </message>
    <message>
        <source>&gt; 3σ</source>
        <translation>&gt; 3σ</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>Comparison with the six-position calibration</source>
        <translation>与六位置标定的比较</translation>
    </message>
    <message>
        <source>As in the paper&apos;s Table 5: the discrete and the system-level estimate with their 1σ, and the difference system minus discrete; its sigma treats the two as independent. Rows whose difference exceeds 3σ are bold on grey and marked.</source>
        <translation>与论文表 5 相同：离散标定与系统级标定的估计值及其 1σ，以及差值（系统级减离散）；差值的 σ 按两者独立计算。差值超过 3σ 的行以灰底粗体标出。</translation>
    </message>
    <message>
        <source>Info</source>
        <translation>信息</translation>
    </message>
    <message>
        <source>WARNING</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>ERROR</source>
        <translation>错误</translation>
    </message>
    <message>
        <source>Heading and levelling</source>
        <translation>航向与调平</translation>
    </message>
    <message>
        <source>Start-up: %1</source>
        <translation>启动：%1</translation>
    </message>
    <message>
        <source>Where the heading comes from the spec (site.heading_deg), its 1σ of %1 arcmin (filter.attitude_sigma_arcmin, third value) misplaces the horizontal Earth rate by %2 °/h at this latitude; the gyro biases carry that in their sigma only if the heading really is that good.</source>
        <translation>航向取自规格（site.heading_deg）时，其 1σ 为 %1 角分（filter.attitude_sigma_arcmin 的第三个值），在此纬度下使地球自转角速度的水平分量偏差 %2 °/h；只有航向确实达到这一精度时，陀螺零偏的 σ 才包含了这一影响。</translation>
    </message>
    <message>
        <source>Measurement model</source>
        <translation>量测模型</translation>
    </message>
    <message>
        <source>Zero-velocity and zero-position-change updates with 1σ %1 m/s and %2 m, %3 per second; the filter started from the first %4 still.</source>
        <translation>零速与零位置变化更新，1σ 分别为 %1 m/s 和 %2 m，每秒 %3 次；滤波器从最初 %4 的静止开始。</translation>
    </message>
    <message>
        <source>While the unit turned, these sigmas were multiplied by %1 (filter.turning_sigma_factor): a hand turn moves the sensor a few cm and it sees centripetal acceleration.</source>
        <translation>转动期间，这些 σ 乘以 %1（filter.turning_sigma_factor）：手动转动会使传感器移动几厘米，并感受到向心加速度。</translation>
    </message>
    <message>
        <source>WARNING: no noise inflation while turning (filter.turning_sigma_factor = %1): the model treats every turn as a rigid rotation in place, as on a turntable; a hand turn is not one.</source>
        <translation>警告：转动期间未放大噪声（filter.turning_sigma_factor = %1）：模型把每次转动都当作转台上的原地刚体转动，而手动转动并非如此。</translation>
    </message>
    <message>
        <source>What the filter reported</source>
        <translation>滤波器报告的事项</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>WARNING: not observable in this log, their estimates stay near the prior: %1.</source>
        <translation>警告：以下误差项在此记录中不可观，其估计值停留在先验附近：%1。</translation>
    </message>
    <message>
        <source>Six-position calibration</source>
        <translation>六位置标定</translation>
    </message>
    <message>
        <source>Assumptions and warnings</source>
        <translation>假设与警告</translation>
    </message>
    <message>
        <source>The truth columns come from a simulation: the terms the simulator was given.</source>
        <translation>真值列来自仿真：即仿真器所用的误差项。</translation>
    </message>
    <message>
        <source>Turns: %1; %2 in all, still %3 before the first and %4 after the last.</source>
        <translation>转动：%1 次；共 %2，首次转动前静止 %3，最后一次转动后静止 %4。</translation>
    </message>
    <message>
        <source>The planner stopped at: %1.</source>
        <translation>规划器停止原因：%1。</translation>
    </message>
    <message>
        <source>at %1: turn %2, still %3</source>
        <translation>于 %1：转动 %2，静止 %3</translation>
    </message>
    <message>
        <source>then %1 down</source>
        <translation>之后 %1 朝下</translation>
    </message>
    <message>
        <source>predicted: %1 of %2 at target</source>
        <translation>预测：%2 项中 %1 项达到目标</translation>
    </message>
    <message>
        <source>lowest: %1 %2</source>
        <translation>最低：%1 %2</translation>
    </message>
    <message>
        <source>Step %1: rotate %2° about %3</source>
        <translation>第 %1 步：绕 %3 转 %2°</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>计划</translation>
    </message>
    <message>
        <source>Plan: steps %1 to %2 of %3</source>
        <translation>计划：第 %1 至 %2 步（共 %3 步）</translation>
    </message>
    <message>
        <source>(continued)</source>
        <translation>（续）</translation>
    </message>
    <message>
        <source>page %1 of %2</source>
        <translation>第 %1 页，共 %2 页</translation>
    </message>
    <message>
        <source>page %1</source>
        <translation>第 %1 页</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>IMU calibration report</source>
        <translation>IMU 标定报告</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>at target</source>
        <translation>已达目标</translation>
    </message>
    <message>
        <source>below target</source>
        <translation>未达目标</translation>
    </message>
    <message>
        <source>not observable</source>
        <translation>不可观</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>估计值</translation>
    </message>
    <message>
        <source>Observability</source>
        <translation>可观度</translation>
    </message>
    <message>
        <source>Predicted</source>
        <translation>预测值</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Error/σ</source>
        <translation>误差/σ</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>The 21 terms at the end of the run (t = %1), in display units; observability is the degree sqrt(P0/P) the run reached, predicted the plan&apos;s; rows below target in bold on grey.</source>
        <translation>运行结束时（t = %1）的 21 个误差项，以显示单位给出；可观度为运行达到的 sqrt(P0/P)，预测值为计划给出的值；未达目标的行以灰底粗体标出。</translation>
    </message>
    <message>
        <source>Convergence of the estimates</source>
        <translation>估计值的收敛过程</translation>
    </message>
    <message>
        <source>Estimates with their ±1σ band; the truth dashed.</source>
        <translation>估计值及其 ±1σ 带；虚线为真值。</translation>
    </message>
    <message>
        <source>Estimates with their ±1σ band.</source>
        <translation>估计值及其 ±1σ 带。</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>Verdict: the filter diverged; the estimates are not trustworthy.</source>
        <translation>结论：滤波器发散，估计值不可信。</translation>
    </message>
    <message>
        <source>Verdict: every term reached its target.</source>
        <translation>结论：所有误差项均达到目标。</translation>
    </message>
    <message>
        <source>Verdict: target not reached; %1 of %2 terms reached their target.</source>
        <translation>结论：未达到目标；%2 项中有 %1 项达到目标。</translation>
    </message>
    <message>
        <source>Below target: %1.</source>
        <translation>未达目标：%1。</translation>
    </message>
    <message>
        <source>Not observable (degree below %1): %2.</source>
        <translation>不可观（可观度低于 %1）：%2。</translation>
    </message>
    <message>
        <source>Spec</source>
        <translation>规格</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>记录</translation>
    </message>
    <message>
        <source>Discrete result</source>
        <translation>离散标定结果</translation>
    </message>
    <message>
        <source>Sensor spec</source>
        <translation>传感器规格</translation>
    </message>
    <message>
        <source>Sensor: %1</source>
        <translation>传感器：%1</translation>
    </message>
    <message>
        <source>Date: %1</source>
        <translation>日期：%1</translation>
    </message>
    <message>
        <source>Site: latitude %1°, height %2 m; heading of body x at the start %3° (from north towards east)</source>
        <translation>地点：纬度 %1°，高度 %2 m；起始时载体 x 轴航向 %3°（自北向东）</translation>
    </message>
    <message>
        <source>Six-pos.</source>
        <translation>六位置</translation>
    </message>
    <message>
        <source>6p</source>
        <translation>六位置</translation>
    </message>
    <message>
        <source>Multi-pos.</source>
        <translation>多位置</translation>
    </message>
    <message>
        <source>mp</source>
        <translation>多位置</translation>
    </message>
    <message>
        <source>Comparison with the multi-position calibration</source>
        <translation>与多位置标定的比较</translation>
    </message>
    <message>
        <source>Comparison with the six-position and multi-position calibrations</source>
        <translation>与六位置及多位置标定的比较</translation>
    </message>
    <message>
        <source>As in the paper&apos;s Table 5, with the multi-position calibration as a third column: each estimate with its 1σ. A row is bold on grey where the system-level estimate differs from one of the others by more than 3σ of the difference (the two taken as independent); the last column names which.</source>
        <translation>与论文表 5 相同，并以多位置标定作为第三列：各估计值及其 1σ。系统级估计与其他任一方法之差超过差值的 3σ（两者按独立计算）时，该行以灰底粗体标出，最后一列注明是哪一种方法。</translation>
    </message>
    <message>
        <source>Model mismatch: the data do not fit the error model; every sigma is inflated by %1.</source>
        <translation>模型失配：数据与误差模型不符；所有 σ 均放大 %1 倍。</translation>
    </message>
    <message>
        <source>coarse stage from the gravity norm of the still poses</source>
        <translation>粗标定阶段基于各静止姿态的重力模值</translation>
    </message>
    <message>
        <source>coarse stage from the still poses on the six faces</source>
        <translation>粗标定阶段基于六个面上的静止姿态</translation>
    </message>
    <message>
        <source>coarse stage skipped (see the last page)</source>
        <translation>跳过粗标定阶段（见最后一页）</translation>
    </message>
    <message>
        <source>no coarse stage (the prior is within the filter&apos;s linear range)</source>
        <translation>无粗标定阶段（先验在滤波器的线性范围内）</translation>
    </message>
    <message>
        <source>Calibration: %1; %2.</source>
        <translation>标定：%1；%2。</translation>
    </message>
    <message>
        <source>Multi-position result</source>
        <translation>多位置标定结果</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>actual: at %1, turn %2</source>
        <translation>实际：于 %1，转动 %2</translation>
    </message>
    <message>
        <source>then %1 down · re-planned</source>
        <translation>之后 %1 朝下 · 重新规划</translation>
    </message>
    <message>
        <source>WARNING: the filter saw %1 where the plan has %2.</source>
        <translation>警告：滤波器检测到%1，而计划有 %2 次转动。</translation>
    </message>
    <message>
        <source>%1 turn</source>
        <translation>%1 次转动</translation>
    </message>
    <message>
        <source>%1 turns</source>
        <translation>%1 次转动</translation>
    </message>
    <message>
        <source>%1 of %2 terms at target</source>
        <translation>%2 项中 %1 项达到目标</translation>
    </message>
    <message>
        <source>The path made, as found in the log (no plan was followed): %1 between still poses, %2 from the filter&apos;s start at t = %3 (the first still period of %4); still %5 at the start and %6 at the end. Predicted by the analysis of this path: %7.</source>
        <translation>日志中实际走过的路径（未按计划进行）：静止姿态之间共%1，从滤波器起点 t = %3（第一个长于 %4 的静止段）起共 %2；开始静止 %5，结束静止 %6。按此路径分析的预测：%7。</translation>
    </message>
    <message>
        <source>%1 motion</source>
        <translation>%1 次运动</translation>
    </message>
    <message>
        <source>%1 motions</source>
        <translation>%1 次运动</translation>
    </message>
    <message>
        <source>Predicted at the end: %1.</source>
        <translation>结束时的预测：%1。</translation>
    </message>
    <message>
        <source>Turn %1: %2° about %3</source>
        <translation>第 %1 次转动：绕 %3 转 %2°</translation>
    </message>
    <message>
        <source>Turn %1: %2° about an oblique axis</source>
        <translation>第 %1 次转动：绕斜轴转 %2°</translation>
    </message>
    <message>
        <source>at %1: turning %2, then still %3</source>
        <translation>于 %1：转动 %2，然后静止 %3</translation>
    </message>
    <message>
        <source>then on no face (a free pose)</source>
        <translation>然后不在任何面上（自由姿态）</translation>
    </message>
    <message>
        <source>The path made</source>
        <translation>实际路径</translation>
    </message>
    <message>
        <source>The path made: turns %1 to %2 of %3</source>
        <translation>实际路径：第 %1 至 %2 次转动，共 %3 次</translation>
    </message>
    <message>
        <source>%1 in the log&apos;s path</source>
        <translation>日志路径中 %1 次</translation>
    </message>
    <message>
        <source>%1 planned</source>
        <translation>计划 %1 次</translation>
    </message>
    <message>
        <source>Run: %1 of log from t = %2; %3, %4; %5 and %6 (last page).</source>
        <translation>运行：从 t = %2 起共 %1 的日志；%3，%4；%5，%6（见最后一页）。</translation>
    </message>
    <message>
        <source>%1 turn seen</source>
        <translation>检测到 %1 次转动</translation>
    </message>
    <message>
        <source>%1 turns seen</source>
        <translation>检测到 %1 次转动</translation>
    </message>
    <message>
        <source>%1 warning</source>
        <translation>%1 个警告</translation>
    </message>
    <message>
        <source>%1 warnings</source>
        <translation>%1 个警告</translation>
    </message>
    <message>
        <source>%1 error</source>
        <translation>%1 个错误</translation>
    </message>
    <message>
        <source>%1 errors</source>
        <translation>%1 个错误</translation>
    </message>
    <message>
        <source>%1 filter pass</source>
        <translation>%1 遍滤波</translation>
    </message>
    <message>
        <source>%1 filter passes</source>
        <translation>%1 遍滤波</translation>
    </message>
    <message>
        <source>%1 to the fixed point (the last moved no term by more than %2 σ)</source>
        <translation>%1 达到不动点（最后一遍任何误差项的变化都不超过 %2 σ）</translation>
    </message>
    <message>
        <source>%1, no fixed point (the last moved a term by %2 σ)</source>
        <translation>%1，未达到不动点（最后一遍有误差项变化了 %2 σ）</translation>
    </message>
    <message>
        <source>Model options</source>
        <translation>模型选项</translation>
    </message>
    <message>
        <source>on</source>
        <translation>开启</translation>
    </message>
    <message>
        <source>off</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1，%2</translation>
    </message>
    <message>
        <source>decided from the log</source>
        <translation>由日志决定</translation>
    </message>
    <message>
        <source>from the spec</source>
        <translation>来自规格</translation>
    </message>
    <message>
        <source>%1: %2 (%3)</source>
        <translation>%1：%2（%3）</translation>
    </message>
    <message>
        <source>Verdict: not converged; the filter passes reached no fixed point (the last moved a term by %1 σ), and the sigmas do not count what a further pass would move.</source>
        <translation>结论：未收敛；滤波迭代未达到不动点（最后一次迭代使某项改变了 %1 σ），其 σ 未计入再迭代一次仍会带来的改变。</translation>
    </message>
    <message>
        <source>%1 [%2, %3]</source>
        <translation>%1 [%2, %3]</translation>
    </message>
    <message>
        <source>&lt; %1</source>
        <translation>&lt; %1</translation>
    </message>
    <message>
        <source>ARW (%1)</source>
        <translation>角度随机游走 (%1)</translation>
    </message>
    <message>
        <source>VRW (%1)</source>
        <translation>速度随机游走 (%1)</translation>
    </message>
    <message>
        <source>Gyro</source>
        <translation>陀螺</translation>
    </message>
    <message>
        <source>Accel.</source>
        <translation>加速度计</translation>
    </message>
    <message>
        <source>Bias instability (%1)</source>
        <translation>零偏不稳定性 (%1)</translation>
    </message>
    <message>
        <source>Floor τ (s)</source>
        <translation>底部 τ (s)</translation>
    </message>
    <message>
        <source>Rate RW (%1)</source>
        <translation>速率随机游走 (%1)</translation>
    </message>
    <message>
        <source>spec</source>
        <translation>规格</translation>
    </message>
    <message>
        <source>%1 samples, %2 at %3 Hz</source>
        <translation>%1 个样本，%2，%3 Hz</translation>
    </message>
    <message>
        <source>the log&apos;s first still period, %1 to %2 (%3), where the filter starts and the model check reads the noise</source>
        <translation>日志的第一个静止段，%1 至 %2（%3），即滤波器起始、模型检验读取噪声之处</translation>
    </message>
    <message>
        <source>the whole still recording (%1)</source>
        <translation>整段静止记录（%1）</translation>
    </message>
    <message>
        <source>Noise</source>
        <translation>噪声</translation>
    </message>
    <message>
        <source>The overlapping Allan deviation of %1, each axis with its 95 % interval, and the figures read off it by the slope method of IEEE Std 952: white noise at 1 s, the bias instability at the flat floor (over 0.664), the rate random walk (RW) at 3 s. &quot;&lt; x&quot;: the curve does not show the term, x is an upper bound. The spec&apos;s row gives its white noise and its Gauss-Markov bias as the floor its Allan deviation reaches. Bold on grey: white noise above the spec&apos;s beyond its interval, so that the filter&apos;s noise model is too low.</source>
        <translation>%1的重叠 Allan 标准差，每个轴附 95 % 区间，以及按 IEEE Std 952 斜率法读出的指标：白噪声取 1 s 处，零偏不稳定性取平坦底部（除以 0.664），速率随机游走（RW）取 3 s 处。“&lt; x”：曲线未显示该项，x 为上界。规格行给出规格的白噪声，以及其高斯-马尔可夫零偏在 Allan 标准差上达到的底部。灰底粗体：白噪声超出规格且超出其区间，即滤波器的噪声模型偏低。</translation>
    </message>
    <message numerus="yes">
        <source>%n step(s) longer than 1.5 sample intervals: the curve takes the samples as evenly spaced.</source>
        <translation>
            <numerusform>%n 个步长超过 1.5 个采样间隔：曲线按等间隔样本计算。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>imucal::widgets::AllanPlot</name>
    <message>
        <source>Gyro</source>
        <translation>陀螺仪</translation>
    </message>
    <message>
        <source>Accelerometer</source>
        <translation>加速度计</translation>
    </message>
    <message>
        <source>Cluster time τ (s)</source>
        <translation>簇时间 τ (s)</translation>
    </message>
    <message>
        <source>Allan deviation (deg/h)</source>
        <translation>Allan 偏差 (deg/h)</translation>
    </message>
    <message>
        <source>Allan deviation (µg)</source>
        <translation>Allan 偏差 (µg)</translation>
    </message>
</context>
<context>
    <name>imucal::widgets::ComparisonTableModel</name>
    <message>
        <source>The difference is larger than 3σ of the difference</source>
        <translation>差值大于差值的 3σ</translation>
    </message>
    <message>
        <source>System-level minus discrete</source>
        <translation>系统级减离散</translation>
    </message>
    <message>
        <source>1σ of the value on its left</source>
        <translation>左侧数值的 1σ</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>误差项</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Discrete</source>
        <translation>离散标定</translation>
    </message>
    <message>
        <source>System-level</source>
        <translation>系统级</translation>
    </message>
    <message>
        <source>Difference</source>
        <translation>差值</translation>
    </message>
    <message>
        <source>Truth</source>
        <translation>真值</translation>
    </message>
    <message>
        <source>±1σ</source>
        <translation>±1σ</translation>
    </message>
</context>
<context>
    <name>imucal::widgets::ConvergencePlot</name>
    <message>
        <source>Time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <source>Drag to zoom in, Shift+drag to pan, Ctrl+wheel to zoom; double-click or right click for the whole run</source>
        <translation>拖动以放大，Shift+拖动以平移，Ctrl+滚轮缩放；双击或右键显示整个运行过程</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>%1 s, %2</source>
        <translation>%1 s，%2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
</context>
<context>
    <name>imucal::widgets::CubeView</name>
    <message>
        <source>wrong way</source>
        <translation>方向反了</translation>
    </message>
    <message>
        <source>not turning</source>
        <translation>未在转动</translation>
    </message>
    <message>
        <source>too slow</source>
        <translation>太慢</translation>
    </message>
    <message>
        <source>about right</source>
        <translation>合适</translation>
    </message>
    <message>
        <source>too fast</source>
        <translation>太快</translation>
    </message>
    <message>
        <source>%1 of %2°</source>
        <translation>已转 %1°，共 %2°</translation>
    </message>
    <message>
        <source>%1°/s — plan %2°/s · %3</source>
        <translation>%1°/s — 计划 %2°/s · %3</translation>
    </message>
    <message>
        <source>starting or stopping</source>
        <translation>正在起动或停止</translation>
    </message>
</context>
<context>
    <name>imucal::widgets::LogImportDialog</name>
    <message>
        <source>(not used)</source>
        <translation>（不使用）</translation>
    </message>
    <message>
        <source>time</source>
        <translation>时间</translation>
    </message>
    <message>
        <source>sample counter</source>
        <translation>采样计数</translation>
    </message>
    <message>
        <source>gyro x</source>
        <translation>陀螺 x</translation>
    </message>
    <message>
        <source>gyro y</source>
        <translation>陀螺 y</translation>
    </message>
    <message>
        <source>gyro z</source>
        <translation>陀螺 z</translation>
    </message>
    <message>
        <source>accelerometer x</source>
        <translation>加速度计 x</translation>
    </message>
    <message>
        <source>accelerometer y</source>
        <translation>加速度计 y</translation>
    </message>
    <message>
        <source>accelerometer z</source>
        <translation>加速度计 z</translation>
    </message>
    <message>
        <source>from the time column</source>
        <translation>来自时间列</translation>
    </message>
    <message>
        <source>from the lines before the header</source>
        <translation>来自表头前的行</translation>
    </message>
    <message>
        <source>not in the file: the spec&apos;s; give the log&apos;s</source>
        <translation>文件中没有：当前为规格中的值，请给出日志的采样率</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>ms</source>
        <translation>ms</translation>
    </message>
    <message>
        <source>µs</source>
        <translation>µs</translation>
    </message>
    <message>
        <source>°/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <source>counts</source>
        <translation>计数</translation>
    </message>
    <message>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <source>g</source>
        <translation>g</translation>
    </message>
    <message>
        <source>Import a log: %1</source>
        <translation>导入日志：%1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>The line that names the columns; the lines before it are the logger&apos;s own</source>
        <translation>给出列名的那一行；它之前的行是记录程序自己的信息</translation>
    </message>
    <message>
        <source>Column</source>
        <translation>列</translation>
    </message>
    <message>
        <source>First values</source>
        <translation>前几个值</translation>
    </message>
    <message>
        <source>Is</source>
        <translation>含义</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>°/s per count</source>
        <translation>每计数 °/s</translation>
    </message>
    <message>
        <source>mg per count</source>
        <translation>每计数 mg</translation>
    </message>
    <message>
        <source>Header line</source>
        <translation>表头行</translation>
    </message>
    <message>
        <source>Time in</source>
        <translation>时间单位</translation>
    </message>
    <message>
        <source>Gyro in</source>
        <translation>陀螺单位</translation>
    </message>
    <message>
        <source>Accelerometer in</source>
        <translation>加速度计单位</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>采样率</translation>
    </message>
    <message>
        <source>Use for the spec</source>
        <translation>用于规格</translation>
    </message>
    <message>
        <source>The first lines of %1:</source>
        <translation>%1 的前几行：</translation>
    </message>
    <message>
        <source>as given</source>
        <translation>按所给</translation>
    </message>
    <message>
        <source>Reads: %1 samples, %2 s.</source>
        <translation>可以读取：%1 个采样，%2 s。</translation>
    </message>
    <message>
        <source>Does not read yet: %1</source>
        <translation>尚不能读取：%1</translation>
    </message>
    <message>
        <source>say which column holds each gyro and accelerometer axis</source>
        <translation>请指出每个陀螺和加速度计轴所在的列</translation>
    </message>
    <message>
        <source>give the gyro&apos;s °/s per count</source>
        <translation>请给出陀螺每个计数对应的 °/s</translation>
    </message>
    <message>
        <source>give the accelerometer&apos;s mg per count</source>
        <translation>请给出加速度计每个计数对应的 mg</translation>
    </message>
    <message>
        <source>give the sample rate</source>
        <translation>请给出采样率</translation>
    </message>
    <message>
        <source>cannot read %1</source>
        <translation>无法读取 %1</translation>
    </message>
    <message>
        <source>line %1 (&quot;%2&quot;)</source>
        <translation>第 %1 行（“%2”）</translation>
    </message>
    <message>
        <source>%1 has %2 fields, where there are %3 columns</source>
        <translation>%1 有 %2 个字段，而列数为 %3</translation>
    </message>
    <message>
        <source>%1 is not a row of numbers</source>
        <translation>%1 不是一行数值</translation>
    </message>
    <message>
        <source>no rows: the file holds only blank lines and comments</source>
        <translation>没有数据行：文件中只有空行和注释</translation>
    </message>
    <message>
        <source>no rows of numbers: from %1 on, no line is numbers separated by commas, spaces or tabs, nor a header line followed by such a line</source>
        <translation>没有数值行：从%1起，没有一行是以逗号、空格或制表符分隔的数值，也没有其后紧跟这样一行的表头行</translation>
    </message>
    <message>
        <source>No header line and no rows of numbers found.</source>
        <translation>没有找到表头行，也没有找到数值行。</translation>
    </message>
    <message>
        <source>Header line: line %1 names the columns.</source>
        <translation>表头行：第 %1 行给出列名。</translation>
    </message>
    <message>
        <source>No header line: the columns are taken by position, the rows from line %1 on.</source>
        <translation>没有表头行：按位置确定各列，数据行从第 %1 行开始。</translation>
    </message>
    <message>
        <source>MotionCal &quot;Raw:&quot; records from line %1 on: accelerometer, gyro and magnetometer counts, the magnetometer not used; the scales are the spec&apos;s, else MotionCal&apos;s (16 counts per °/s, 8192 per g).</source>
        <translation>从第 %1 行起为 MotionCal 的“Raw:”记录：加速度计、陀螺和磁力计的计数，磁力计不使用；比例取规格中的值，没有时取 MotionCal 的值（每 °/s 16 个计数，每 g 8192 个计数）。</translation>
    </message>
    <message>
        <source>column %1</source>
        <translation>第 %1 列</translation>
    </message>
</context>
<context>
    <name>imucal::widgets::ObservabilityPlot</name>
    <message>
        <source>Observability degree</source>
        <translation>可观度</translation>
    </message>
    <message>
        <source>Degree √(P₀/P)</source>
        <translation>可观度 √(P₀/P)</translation>
    </message>
    <message>
        <source>target %1</source>
        <translation>目标 %1</translation>
    </message>
    <message>
        <source>%1 of %2 at target, weakest %3 %4</source>
        <translation>%2 项中 %1 项达到目标，最弱 %3 %4</translation>
    </message>
    <message>
        <source>Observability degree: %1</source>
        <translation>可观度：%1</translation>
    </message>
</context>
<context>
    <name>imucal::widgets::PlanTableModel</name>
    <message>
        <source>Baseline</source>
        <translation>基准</translation>
    </message>
    <message>
        <source>End</source>
        <translation>结束</translation>
    </message>
    <message>
        <source>hold still</source>
        <translation>保持静止</translation>
    </message>
    <message>
        <source>+%1° about %2</source>
        <translation>绕 %2 转 +%1°</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>步骤</translation>
    </message>
    <message>
        <source>%1 (re-planned)</source>
        <translation>%1（重新规划）</translation>
    </message>
    <message>
        <source>The step</source>
        <translation>步骤</translation>
    </message>
    <message>
        <source>The turn: its angle and the body axis it turns about</source>
        <translation>转动：角度及所绕的载体轴</translation>
    </message>
    <message>
        <source>When the step starts (s from the start)</source>
        <translation>该步开始的时刻（从开始算起，s）</translation>
    </message>
    <message>
        <source>How long its turn and the still after it take (s)</source>
        <translation>转动及其后静止所用的时间（s）</translation>
    </message>
    <message>
        <source>The face down after the turn</source>
        <translation>转动后朝下的面</translation>
    </message>
    <message>
        <source>The smallest predicted observability degree after the step</source>
        <translation>该步之后预测的最小可观度</translation>
    </message>
    <message>
        <source>The term with that smallest degree</source>
        <translation>可观度最小的误差项</translation>
    </message>
    <message>
        <source>Turn</source>
        <translation>转动</translation>
    </message>
    <message>
        <source>At (s)</source>
        <translation>时刻 (s)</translation>
    </message>
    <message>
        <source>Takes (s)</source>
        <translation>用时 (s)</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>朝下</translation>
    </message>
    <message>
        <source>Lowest</source>
        <translation>最小</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>误差项</translation>
    </message>
</context>
<context>
    <name>imucal::widgets::SpecPanel</name>
    <message>
        <source>Bias (1σ)</source>
        <translation>零偏 (1σ)</translation>
    </message>
    <message>
        <source>Scale factor (1σ)</source>
        <translation>标度因数 (1σ)</translation>
    </message>
    <message>
        <source>Non-orthogonality (1σ)</source>
        <translation>非正交 (1σ)</translation>
    </message>
    <message>
        <source>Angle random walk</source>
        <translation>角度随机游走</translation>
    </message>
    <message>
        <source>Bias instability</source>
        <translation>零偏不稳定性</translation>
    </message>
    <message>
        <source>0: none</source>
        <translation>0：无</translation>
    </message>
    <message>
        <source>Bias correlation time</source>
        <translation>零偏相关时间</translation>
    </message>
    <message>
        <source>Quantization</source>
        <translation>量化</translation>
    </message>
    <message>
        <source>Full scale</source>
        <translation>量程</translation>
    </message>
    <message>
        <source>0: not known</source>
        <translation>0：未知</translation>
    </message>
    <message>
        <source>Velocity random walk</source>
        <translation>速度随机游走</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>采样率</translation>
    </message>
    <message>
        <source>Zero-motion updates</source>
        <translation>零运动更新</translation>
    </message>
    <message>
        <source>Updates per second, at most the sample rate</source>
        <translation>每秒更新次数，不超过采样率</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>纬度</translation>
    </message>
    <message>
        <source>North positive</source>
        <translation>北纬为正</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>高度</translation>
    </message>
    <message>
        <source>Heading of body x</source>
        <translation>载体 x 轴航向</translation>
    </message>
    <message>
        <source>Azimuth of body x at the start, from north towards east, as far as you know it. Its uncertainty is the initial attitude 1σ (Up); a 10° error misplaces the Earth rate by about 2 °/h.</source>
        <translation>起始时载体 x 轴的方位角，自北向东，按您所知填写。其不确定度即初始姿态 1σ（天向）；10° 的误差会使地球自转角速度偏差约 2 °/h。</translation>
    </message>
    <message>
        <source>Initial attitude 1σ East</source>
        <translation>初始姿态 1σ 东向</translation>
    </message>
    <message>
        <source>Initial attitude 1σ North</source>
        <translation>初始姿态 1σ 北向</translation>
    </message>
    <message>
        <source>Initial attitude 1σ Up</source>
        <translation>初始姿态 1σ 天向</translation>
    </message>
    <message>
        <source>The uncertainty of the heading of body x</source>
        <translation>载体 x 轴航向的不确定度</translation>
    </message>
    <message>
        <source>Zero-velocity 1σ</source>
        <translation>零速 1σ</translation>
    </message>
    <message>
        <source>Zero-position 1σ</source>
        <translation>零位置 1σ</translation>
    </message>
    <message>
        <source>Factor while turning</source>
        <translation>转动时放大系数</translation>
    </message>
    <message>
        <source>Measurement 1σ multiplier while the unit turns: 1 for a turntable, more for hand rotation</source>
        <translation>转动时量测 1σ 的放大倍数：转台为 1，手动转动应更大</translation>
    </message>
    <message>
        <source>Still time to start</source>
        <translation>起始静止时间</translation>
    </message>
    <message>
        <source>Rotation rate</source>
        <translation>转动角速度</translation>
    </message>
    <message>
        <source>Rotation angle</source>
        <translation>转动角度</translation>
    </message>
    <message>
        <source>Still after each turn</source>
        <translation>每次转动后静止</translation>
    </message>
    <message>
        <source>Initial still</source>
        <translation>初始静止</translation>
    </message>
    <message>
        <source>Final still</source>
        <translation>最终静止</translation>
    </message>
    <message>
        <source>Target observability</source>
        <translation>目标可观度</translation>
    </message>
    <message>
        <source>Planning stops when every term&apos;s degree reaches it</source>
        <translation>所有误差项的可观度都达到该值时停止规划</translation>
    </message>
    <message>
        <source>Maximum rotations</source>
        <translation>最大转动次数</translation>
    </message>
    <message>
        <source>Gyroscope</source>
        <translation>陀螺仪</translation>
    </message>
    <message>
        <source>Accelerometer</source>
        <translation>加速度计</translation>
    </message>
    <message>
        <source>Sampling</source>
        <translation>采样</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>地点</translation>
    </message>
    <message>
        <source>Filter</source>
        <translation>滤波器</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>计划</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Load…</source>
        <translation>加载…</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>保存…</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>预设</translation>
    </message>
    <message>
        <source>“%1” is not a number</source>
        <translation>“%1”不是数字</translation>
    </message>
    <message>
        <source>must be a whole number</source>
        <translation>必须是整数</translation>
    </message>
    <message>
        <source>%1 %2 is more than is plausible (%3 %2); is it in the right unit?</source>
        <translation>%1 %2 超出合理范围（%3 %2）；单位是否正确？</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>The spec is valid.</source>
        <translation>规格有效。</translation>
    </message>
    <message>
        <source>Not loaded: %1</source>
        <translation>未加载：%1</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>未保存：%1</translation>
    </message>
    <message>
        <source>Load sensor spec</source>
        <translation>加载传感器规格</translation>
    </message>
    <message>
        <source>Sensor specs (*.json)</source>
        <translation>传感器规格 (*.json)</translation>
    </message>
    <message>
        <source>Save sensor spec</source>
        <translation>保存传感器规格</translation>
    </message>
    <message>
        <source>Filter passes at most</source>
        <translation>滤波最多遍数</translation>
    </message>
    <message>
        <source>Passes of the filter when re-linearizing to a fixed point</source>
        <translation>重新线性化至不动点时滤波器的最多运行遍数</translation>
    </message>
    <message>
        <source>g-sensitivity (1σ)</source>
        <translation>g 敏感度 (1σ)</translation>
    </message>
    <message>
        <source>Carried while turning</source>
        <translation>转动时的搬移距离</translation>
    </message>
    <message>
        <source>How far the unit may be moved during a turn: the position is held only within each still period. 0: it turns in place</source>
        <translation>转动过程中器件可能被移动的距离：位置只在每个静止段内保持不变。0：原地转动</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>未给出</translation>
    </message>
    <message>
        <source>off</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>%1 › %2</source>
        <translation>%1 › %2</translation>
    </message>
    <message>
        <source>%1 (%2): %3</source>
        <translation>%1（%2）：%3</translation>
    </message>
    <message>
        <source>1 field needs attention: %1</source>
        <translation>1 个字段需要处理：%1</translation>
    </message>
    <message>
        <source>%1 fields need attention: %2</source>
        <translation>%1 个字段需要处理：%2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>、</translation>
    </message>
    <message>
        <source>Not saved: correct the marked fields first.</source>
        <translation>未保存：请先更正标出的字段。</translation>
    </message>
    <message>
        <source>custom</source>
        <translation>自定义</translation>
    </message>
    <message>
        <source>normal gravity formula</source>
        <translation>正常重力公式</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>Rate error per g of specific force, the prior 1σ of each of the nine terms G.
auto: on where the still poses&apos; mean rates fit G f better than a bias alone, held out and by an F-test at 1 %; the prior from that fit.
off: no G (21 terms, 30 filter states). A number: that prior.</source>
        <translation>每 g 比力引起的角速度误差，G 的九项各自的先验 1σ。
自动：当各静止姿态的平均角速度用 G f 拟合优于单独的零偏时（留一验证并经 1 % 的 F 检验）开启；先验取自该拟合。
关闭：不含 G（21 项，滤波器 30 个状态）。数字：即该先验。</translation>
    </message>
    <message>
        <source>Turned about a fixed centre (turntable, gimbal)</source>
        <translation>绕固定中心转动（转台、云台）</translation>
    </message>
    <message>
        <source>The unit turns about a fixed centre, as on a turntable or a gimbal, and is not carried. Unchecked: it is turned by hand and carried up to “Carried while turning” (0.3 m unless you say); a fixture that is lifted and set down is carried.</source>
        <translation>器件绕固定中心转动（如转台或云台上），不被搬移。不勾选：用手转动，并可被搬移至多“转动时的搬移距离”（未指定时为 0.3 m）；被拿起再放下的夹具也算搬移。</translation>
    </message>
    <message>
        <source>Rotation during holds</source>
        <translation>持握时的转动</translation>
    </message>
    <message>
        <source>The hand&apos;s rotation rate while it holds the unit still, RMS per axis.
auto: from the tilt the accelerometers see within the held poses beyond their noise (chi-square at 1 %).
off: the unit rests. A number: that rate.</source>
        <translation>手持器件静止时手的转动角速度，每轴均方根。
自动：由加速度计在各静止姿态内看到的超出其噪声的倾斜决定（1 % 的卡方检验）。
关闭：器件静止不动。数字：即该角速度。</translation>
    </message>
    <message>
        <source>Local gravity</source>
        <translation>当地重力</translation>
    </message>
    <message>
        <source>The site&apos;s gravity where you know it (a gravity survey). Empty: the normal gravity formula at the latitude and height; the model check allows for its error (about 0.5 mm/s², more in mountains).</source>
        <translation>已知时填写当地重力（重力测量值）。留空：按纬度和高度用正常重力公式；模型检验会计入其误差（约 0.5 mm/s²，山区更大）。</translation>
    </message>
    <message>
        <source>Turn closure</source>
        <translation>转动闭合</translation>
    </message>
    <message>
        <source>The attitude 1σ a turn leaves per √(g·s) of specific force beyond gravity: hand turns that do not close.
auto: from how far the motions between still poses miss the change of the gravity direction, on where a likelihood ratio against none passes its 1 % bound.
off: turns close. A number: that 1σ.</source>
        <translation>每 √(g·s) 超出重力的比力在一次转动后留下的姿态 1σ：不闭合的手动转动。
自动：由静止姿态之间的运动与重力方向变化的偏差决定，当相对于无此项的似然比超过其 1 % 界限时开启。
关闭：转动闭合。数字：即该 1σ。</translation>
    </message>
    <message>
        <source>Noise from the log</source>
        <translation>由日志测定噪声</translation>
    </message>
    <message>
        <source>auto: the ARW and VRW of the first still period (Allan deviation at 1 s) where they differ from the spec&apos;s beyond what its length can tell.
off: the spec&apos;s ARW and VRW as given.</source>
        <translation>自动：当第一个静止段的 ARW 和 VRW（1 s 处的 Allan 偏差）与规格值的差异超出其长度所能分辨的范围时，采用测得值。
关闭：按规格给出的 ARW 和 VRW。</translation>
    </message>
    <message>
        <source>Hand motion</source>
        <translation>手持运动</translation>
    </message>
    <message>
        <source>“%1” is not “%2”, “%3” or a number</source>
        <translation>“%1”不是“%2”、“%3”或数字</translation>
    </message>
    <message>
        <source>must lie between %1 and %2</source>
        <translation>必须在 %1 到 %2 之间</translation>
    </message>
    <message>
        <source>must lie between %1 and %2, or be empty</source>
        <translation>必须在 %1 到 %2 之间，或留空</translation>
    </message>
    <message>
        <source>must lie between %1 and %2, or be 0</source>
        <translation>必须在 %1 到 %2 之间，或为 0</translation>
    </message>
</context>
<context>
    <name>imucal::widgets::TermGroup</name>
    <message>
        <source>Gyro bias</source>
        <translation>陀螺零偏</translation>
    </message>
    <message>
        <source>Gyro scale factor</source>
        <translation>陀螺标度因数</translation>
    </message>
    <message>
        <source>Gyro non-orthogonality</source>
        <translation>陀螺非正交</translation>
    </message>
    <message>
        <source>Accelerometer bias</source>
        <translation>加速度计零偏</translation>
    </message>
    <message>
        <source>Accelerometer scale factor</source>
        <translation>加速度计标度因数</translation>
    </message>
    <message>
        <source>Accelerometer non-orthogonality</source>
        <translation>加速度计非正交</translation>
    </message>
    <message>
        <source>Gyro g-sensitivity</source>
        <translation>陀螺 g 敏感度</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::FilterWorker</name>
    <message numerus="yes">
        <source>live, on the coarse terms from %n still poses</source>
        <translation>
            <numerusform>实时，基于 %n 个静止姿态得到的粗标定误差项</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>imucal::workbench::FindingsPanel</name>
    <message>
        <source>log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>live filter</source>
        <translation>实时滤波器</translation>
    </message>
    <message>
        <source>calibration</source>
        <translation>标定</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <source>whole run</source>
        <translation>整个运行</translation>
    </message>
    <message>
        <source>%1 · %2 · %3</source>
        <translation>%1 · %2 · %3</translation>
    </message>
    <message>
        <source>What to do: %1</source>
        <translation>建议：%1</translation>
    </message>
    <message>
        <source>Calibrate again with this change</source>
        <translation>按此修改重新标定</translation>
    </message>
    <message>
        <source>No findings.</source>
        <translation>没有发现。</translation>
    </message>
    <message>
        <source>%1, %2, %3</source>
        <translation>%1，%2，%3</translation>
    </message>
    <message>
        <source>%1 error</source>
        <translation>%1 个错误</translation>
    </message>
    <message>
        <source>%1 errors</source>
        <translation>%1 个错误</translation>
    </message>
    <message>
        <source>%1 warning</source>
        <translation>%1 个警告</translation>
    </message>
    <message>
        <source>%1 warnings</source>
        <translation>%1 个警告</translation>
    </message>
    <message>
        <source>%1 note</source>
        <translation>%1 条说明</translation>
    </message>
    <message>
        <source>%1 notes</source>
        <translation>%1 条说明</translation>
    </message>
    <message>
        <source>%1; %2 with a change to try</source>
        <translation>%1；其中 %2 条附有可尝试的修改</translation>
    </message>
    <message>
        <source>Findings (%1)</source>
        <translation>发现 (%1)</translation>
    </message>
    <message>
        <source>Findings</source>
        <translation>发现</translation>
    </message>
    <message>
        <source>“%1” = %2</source>
        <translation>“%1” = %2</translation>
    </message>
    <message>
        <source>try %1</source>
        <translation>可尝试 %1</translation>
    </message>
    <message>
        <source>on</source>
        <translation>开启</translation>
    </message>
    <message>
        <source>off</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1，%2</translation>
    </message>
    <message>
        <source>model option %1: %2</source>
        <translation>模型选项 %1：%2</translation>
    </message>
    <message>
        <source>info</source>
        <translation>信息</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>error</source>
        <translation>错误</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::GuidancePanel</name>
    <message>
        <source>%p % of the plan</source>
        <translation>已完成计划的 %p %</translation>
    </message>
    <message>
        <source>step %1 of %2 · %3</source>
        <translation>第 %1 步，共 %2 步 · %3</translation>
    </message>
    <message>
        <source>still periods restarted: %1</source>
        <translation>静止段重新开始次数：%1</translation>
    </message>
    <message>
        <source>%1  +%2° about %3  → %4 down</source>
        <translation>%1  绕 %3 转 +%2°  → %4 朝下</translation>
    </message>
    <message>
        <source>(re-planned)</source>
        <translation>（重新规划）</translation>
    </message>
    <message>
        <source>Make the extra turns</source>
        <translation>进行追加转动</translation>
    </message>
    <message>
        <source>Finish now</source>
        <translation>现在结束</translation>
    </message>
    <message>
        <source>%1  %2° about %3</source>
        <translation>%1  绕 %3 转 %2°</translation>
    </message>
    <message>
        <source>%1  %2° about an oblique axis</source>
        <translation>%1  绕斜轴转 %2°</translation>
    </message>
    <message>
        <source>%1  → %2 down</source>
        <translation>%1  → %2 朝下</translation>
    </message>
    <message>
        <source>%1  → on no face</source>
        <translation>%1  → 不在任何面上</translation>
    </message>
    <message>
        <source>%p % of the log</source>
        <translation>已完成日志的 %p %</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::Language</name>
    <message>
        <source>System language</source>
        <translation>系统语言</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::MainWindow</name>
    <message>
        <source>imucal workbench</source>
        <translation>imucal 标定工作台</translation>
    </message>
    <message>
        <source>the spec of the last run does not read (%1); the default preset is used</source>
        <translation>上次运行的规格无法读取（%1）；改用默认预设</translation>
    </message>
    <message>
        <source>Spec</source>
        <translation>规格</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>计划</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>数据源</translation>
    </message>
    <message>
        <source>Observability</source>
        <translation>可观度</translation>
    </message>
    <message>
        <source>Estimates</source>
        <translation>估计值</translation>
    </message>
    <message>
        <source>Compare with a discrete calibration…</source>
        <translation>与离散标定比较…</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>&amp;New session</source>
        <translation>新建会话(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Plan</source>
        <translation>规划(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>开始(&amp;S)</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>停止(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Open session…</source>
        <translation>打开会话(&amp;O)…</translation>
    </message>
    <message>
        <source>&amp;Export report…</source>
        <translation>导出报告(&amp;E)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation>会话(&amp;S)</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>会话</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>Open a saved session</source>
        <translation>打开已保存的会话</translation>
    </message>
    <message>
        <source>no result to export yet</source>
        <translation>还没有可导出的结果</translation>
    </message>
    <message>
        <source>Export the session</source>
        <translation>导出会话</translation>
    </message>
    <message>
        <source>written to %1</source>
        <translation>已写入 %1</translation>
    </message>
    <message>
        <source>cannot export: %1</source>
        <translation>无法导出：%1</translation>
    </message>
    <message>
        <source>Discrete calibration (imucal sixpos)</source>
        <translation>离散标定（imucal sixpos）</translation>
    </message>
    <message>
        <source>Result files (*.json)</source>
        <translation>结果文件 (*.json)</translation>
    </message>
    <message>
        <source>run a session first: there is no system-level result to compare</source>
        <translation>请先运行一次会话：还没有可供比较的系统级结果</translation>
    </message>
    <message>
        <source>cannot compare: %1</source>
        <translation>无法比较：%1</translation>
    </message>
    <message>
        <source>rate %1</source>
        <translation>采样率 %1</translation>
    </message>
    <message>
        <source>the filter diverged: the estimates are those before it did</source>
        <translation>滤波器发散：显示的是发散前的估计值</translation>
    </message>
    <message>
        <source>Plots: %1</source>
        <translation>曲线：%1</translation>
    </message>
    <message>
        <source>cannot plan while the spec has a problem: %1</source>
        <translation>规格存在问题，无法规划：%1</translation>
    </message>
    <message>
        <source>folder: &lt;a href=&quot;%1&quot;&gt;%2&lt;/a&gt;</source>
        <translation>文件夹：&lt;a href=&quot;%1&quot;&gt;%2&lt;/a&gt;</translation>
    </message>
    <message>
        <source>cannot write the report: %1</source>
        <translation>无法写入报告：%1</translation>
    </message>
    <message>
        <source>Stop the running session? The filter finishes on the samples so far, and its result is kept in the session folder, marked partial.</source>
        <translation>是否停止正在运行的会话？滤波器将基于目前的采样完成计算，其结果标记为部分结果，保存在会话文件夹中。</translation>
    </message>
    <message>
        <source>&amp;Re-plan after every step</source>
        <translation>每步之后重新规划(&amp;R)</translation>
    </message>
    <message>
        <source>Plan the rest again from the filter&apos;s covariance after every step, not only when the unit ends up on another face than planned</source>
        <translation>每一步之后都根据滤波器的协方差重新规划其余步骤，而不仅是在器件落到计划之外的面上时</translation>
    </message>
    <message>
        <source>Stop and keep the partial result</source>
        <translation>停止并保留部分结果</translation>
    </message>
    <message>
        <source>Quit without a result</source>
        <translation>不保留结果直接退出</translation>
    </message>
    <message>
        <source>Show the &amp;set-up (spec, plan, source)</source>
        <translation>显示设置（规格、计划、数据源）(&amp;S)</translation>
    </message>
    <message>
        <source>The set-up folds away while a session runs and while its result shows</source>
        <translation>会话运行期间和显示结果时，设置面板会收起</translation>
    </message>
    <message>
        <source>cannot plan: %1</source>
        <translation>无法规划：%1</translation>
    </message>
    <message>
        <source>cannot replay: %1. Load the spec that goes with this log (Spec › Load…), or import the log (Source › Import…) to say what its columns, units and rate are.</source>
        <translation>无法回放：%1。请加载与此日志配套的规格（规格 › 加载…），或导入该日志（数据源 › 导入…），说明其各列、单位和采样率。</translation>
    </message>
    <message>
        <source>cannot make the change: %1</source>
        <translation>无法进行此修改：%1</translation>
    </message>
    <message>
        <source>result: %1</source>
        <translation>结果：%1</translation>
    </message>
    <message>
        <source>A session is running. Stop it and keep the partial result (the filter finishes on the samples so far, then the window closes), or quit without a result?</source>
        <translation>会话正在运行。停止它并保留部分结果（滤波器用已有的采样完成计算，然后关闭窗口），还是不保留结果直接退出？</translation>
    </message>
    <message>
        <source>The filter is finishing a result. Wait for it and keep it, or quit without it?</source>
        <translation>滤波器正在完成结果的计算。等待并保留结果，还是不保留直接退出？</translation>
    </message>
    <message>
        <source>Replay a ROS bag</source>
        <translation>回放 ROS bag</translation>
    </message>
    <message>
        <source>The %1 topic to replay:</source>
        <translation>要回放的 %1 话题：</translation>
    </message>
    <message>
        <source>PDF report (*.pdf)</source>
        <translation>PDF 报告 (*.pdf)</translation>
    </message>
    <message>
        <source>Result file (*.json)</source>
        <translation>结果文件 (*.json)</translation>
    </message>
    <message>
        <source>Noise</source>
        <translation>噪声</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::NoisePanel</name>
    <message>
        <source>The first still period, %1-%2 s (%3 samples): ARW %4 deg/√h (the spec&apos;s %5), VRW %6 µg/√Hz (the spec&apos;s %7), RMS over the axes at 1 s. Dashed: the lines the figures are read from; dotted: upper bounds (imucal noise, README).</source>
        <translation>第一个静止段 %1-%2 s（%3 个样本）：ARW %4 deg/√h（规格为 %5），VRW %6 µg/√Hz（规格为 %7），三轴在 1 s 处的均方根。虚线：读取各指标所用的直线；点线：上界（imucal noise，见 README）。</translation>
    </message>
    <message>
        <source>The noise of the first still period shows here once a session has a result.</source>
        <translation>会话得到结果后，这里显示第一个静止段的噪声。</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::PlanPanel</name>
    <message>
        <source>beam search, k = 6, d = 2 (the best in about a second)</source>
        <translation>束搜索，k = 6，d = 2（约一秒内的最优）</translation>
    </message>
    <message>
        <source>greedy (the paper&apos;s)</source>
        <translation>贪心（论文的方法）</translation>
    </message>
    <message>
        <source>Beam search keeps the 6 best partial plans, looks 2 turns ahead and never ends later than greedy; greedy takes the best turn at each step, as the paper does</source>
        <translation>束搜索保留 6 个最好的部分计划，向前看 2 次转动，结束时间不会晚于贪心；贪心在每一步取最好的转动，与论文相同</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>%1 turn</source>
        <translation>%1 次转动</translation>
    </message>
    <message>
        <source>%1 turns</source>
        <translation>%1 次转动</translation>
    </message>
    <message>
        <source>%1 of %2 terms at target</source>
        <translation>%2 项中 %1 项达到目标</translation>
    </message>
    <message>
        <source>The log&apos;s own path (no plan): %1, %2 s from the filter&apos;s start; predicted by its analysis: %3.</source>
        <translation>日志自身的路径（无计划）：%1，从滤波器起点起 %2 s；按其分析的预测：%3。</translation>
    </message>
    <message>
        <source>%1, %2 s in all; predicted: %3.</source>
        <translation>%1，共 %2 s；预测：%3。</translation>
    </message>
    <message>
        <source>No plan yet: Plan (Ctrl+P) makes one for the spec.</source>
        <translation>尚无计划：“规划”(Ctrl+P) 会为当前规格生成一个。</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::ProblemBar</name>
    <message>
        <source>Dismiss</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>Hide this message</source>
        <translation>隐藏此消息</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::ReplaySource</name>
    <message>
        <source>replay of %1</source>
        <translation>回放 %1</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::ResultTableModel</name>
    <message>
        <source>Term</source>
        <translation>误差项</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>估计值</translation>
    </message>
    <message>
        <source>1σ</source>
        <translation>1σ</translation>
    </message>
    <message>
        <source>Truth</source>
        <translation>真值</translation>
    </message>
    <message>
        <source>Error / σ</source>
        <translation>误差 / σ</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>无</translation>
    </message>
    <message>
        <source>beyond 3σ of truth</source>
        <translation>超出真值 3σ</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>The 1σ the plan predicts at its end</source>
        <translation>计划预测的结束时 1σ</translation>
    </message>
    <message>
        <source>The 1σ the spec&apos;s targets require</source>
        <translation>规格目标所要求的 1σ</translation>
    </message>
    <message>
        <source>Predicted</source>
        <translation>预测</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>目标</translation>
    </message>
    <message>
        <source>Degree</source>
        <translation>可观度</translation>
    </message>
    <message>
        <source>not yet observable</source>
        <translation>尚不可观</translation>
    </message>
    <message>
        <source>The observability degree √(P₀/P) reached; a result&apos;s over its σ inflation, as its 1σ is</source>
        <translation>达到的可观度 √(P₀/P)；最终结果的可观度已除以 σ 放大系数，与其 1σ 一致</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::SerialSource</name>
    <message>
        <source>cannot open the serial port %1: %2</source>
        <translation>无法打开串口 %1：%2</translation>
    </message>
    <message>
        <source>serial %1 at %2 Bd</source>
        <translation>串口 %1，%2 波特</translation>
    </message>
    <message>
        <source>serial %1: %2</source>
        <translation>串口 %1：%2</translation>
    </message>
    <message>
        <source>serial %1: %2; its rows are skipped until a header that reads</source>
        <translation>串口 %1：%2；在出现可读的表头之前，其数据行均被跳过</translation>
    </message>
    <message>
        <source>its samples continue at %1 s</source>
        <translation>其样本从 %1 s 处接续</translation>
    </message>
    <message>
        <source>serial %1: from line %2 on, a new segment: a new header, read in its own units (time %3, gyro %4, accelerometer %5); %6</source>
        <translation>串口 %1：自第 %2 行起为新的一段：新的表头，按其自身单位读取（时间 %3，陀螺 %4，加速度计 %5）；%6</translation>
    </message>
    <message>
        <source>row numbers</source>
        <translation>行号</translation>
    </message>
    <message>
        <source>serial %1: from line %2 on, a new segment: the unit&apos;s clock went back to %3 s after %4 s (a reset); %5</source>
        <translation>串口 %1：自第 %2 行起为新的一段：设备时钟在 %4 s 之后回到 %3 s（复位）；%5</translation>
    </message>
    <message>
        <source>the port went away (unplugged?)</source>
        <translation>端口已消失（被拔出？）</translation>
    </message>
    <message>
        <source>no permission to use the port</source>
        <translation>没有使用该端口的权限</translation>
    </message>
    <message>
        <source>there is no such port</source>
        <translation>没有这个端口</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::Session</name>
    <message>
        <source>set-up</source>
        <translation>设置</translation>
    </message>
    <message>
        <source>planned</source>
        <translation>已规划</translation>
    </message>
    <message>
        <source>initial still period</source>
        <translation>初始静止段</translation>
    </message>
    <message>
        <source>rotate</source>
        <translation>转动</translation>
    </message>
    <message>
        <source>check the face</source>
        <translation>检查朝下的面</translation>
    </message>
    <message>
        <source>dwell</source>
        <translation>停留</translation>
    </message>
    <message>
        <source>final still period</source>
        <translation>最终静止段</translation>
    </message>
    <message>
        <source>finishing</source>
        <translation>收尾中</translation>
    </message>
    <message>
        <source>results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <source>moved during the still period: hold still, it starts again</source>
        <translation>静止段内发生了移动：请保持静止，静止段重新开始</translation>
    </message>
    <message>
        <source>hold still</source>
        <translation>保持静止</translation>
    </message>
    <message>
        <source>hold still %1 s</source>
        <translation>保持静止 %1 s</translation>
    </message>
    <message>
        <source>set up the sensor spec, then plan the session</source>
        <translation>请设置传感器规格，然后规划会话</translation>
    </message>
    <message>
        <source>place the unit with %1 down, then start</source>
        <translation>将器件 %1 面朝下放置，然后开始</translation>
    </message>
    <message>
        <source>rotate %1° about %2</source>
        <translation>绕 %2 转 %1°</translation>
    </message>
    <message>
        <source>wrong face: expected %1 down</source>
        <translation>朝下的面不对：应为 %1 朝下</translation>
    </message>
    <message>
        <source>hold still: checking the face</source>
        <translation>保持静止：正在检查朝下的面</translation>
    </message>
    <message>
        <source>done turning: the filter is finishing</source>
        <translation>转动完成：滤波器正在收尾</translation>
    </message>
    <message>
        <source>results ready</source>
        <translation>结果已就绪</translation>
    </message>
    <message>
        <source>extra turns offered</source>
        <translation>建议追加转动</translation>
    </message>
    <message>
        <source>hold still: planning the next turns from here</source>
        <translation>保持静止：正在从当前位置规划后续转动</translation>
    </message>
    <message>
        <source>not on a face: set the unit down flat on a face</source>
        <translation>未放在某个面上：请将器件平放在一个面上</translation>
    </message>
    <message numerus="yes">
        <source>extra turns: %n would bring %1 of %2 terms to their target; make them, or finish now</source>
        <translation>
            <numerusform>再转 %n 次可使 %2 项中的 %1 项达到目标：进行这些转动，或现在结束</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>a recorded log: %n turns found in %1 s; start to replay it</source>
        <translation>
            <numerusform>已记录的日志：在 %1 s 中找到 %n 次转动；开始即可回放</numerusform>
        </translation>
    </message>
    <message>
        <source>the log: moving until the filter&apos;s start at t = %1 s</source>
        <translation>日志：运动中，直到 t = %1 s 滤波器开始</translation>
    </message>
    <message>
        <source>the log: the still period the filter starts from, %1 s</source>
        <translation>日志：滤波器起始的静止段，%1 s</translation>
    </message>
    <message>
        <source>the log: turn %1 of %2, %3° about %4</source>
        <translation>日志：第 %1 次转动（共 %2 次），绕 %4 转 %3°</translation>
    </message>
    <message>
        <source>the log: turn %1 of %2, %3° about an oblique axis</source>
        <translation>日志：第 %1 次转动（共 %2 次），绕斜轴转 %3°</translation>
    </message>
    <message>
        <source>the log: still after turn %1, %2 s, %3 down</source>
        <translation>日志：第 %1 次转动后静止 %2 s，%3 朝下</translation>
    </message>
    <message>
        <source>the log: still after turn %1, %2 s, on no face</source>
        <translation>日志：第 %1 次转动后静止 %2 s，不在任何面上</translation>
    </message>
    <message>
        <source>the log: the still at its end, %1 s</source>
        <translation>日志：结尾的静止段，%1 s</translation>
    </message>
    <message>
        <source>end of the log: the calibration is running</source>
        <translation>日志结束：正在标定</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::SessionController</name>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>lost %1 samples (%2 garbled lines)</source>
        <translation>丢失 %1 个采样（%2 行损坏）</translation>
    </message>
    <message>
        <source>filter idle</source>
        <translation>滤波器空闲</translation>
    </message>
    <message>
        <source>filter waiting for the still start</source>
        <translation>滤波器等待起始静止</translation>
    </message>
    <message>
        <source>filter failed: %1</source>
        <translation>滤波器失败：%1</translation>
    </message>
    <message>
        <source>filter running, %1 warnings: %2</source>
        <translation>滤波器运行中，%1 条警告：%2</translation>
    </message>
    <message>
        <source>filter healthy</source>
        <translation>滤波器正常</translation>
    </message>
    <message>
        <source>cannot plan: %1</source>
        <translation>无法规划：%1</translation>
    </message>
    <message>
        <source>plan the session before starting it</source>
        <translation>请先规划会话再开始</translation>
    </message>
    <message>
        <source>cannot write the session folder: %1</source>
        <translation>无法写入会话文件夹：%1</translation>
    </message>
    <message>
        <source>the data ended before the session was complete: results up to the last sample</source>
        <translation>数据在会话完成前结束：结果截至最后一个采样</translation>
    </message>
    <message>
        <source>cannot open the session: %1</source>
        <translation>无法打开会话：%1</translation>
    </message>
    <message>
        <source>the session&apos;s last line was cut short (a crash?) and is left out</source>
        <translation>会话的最后一行不完整（可能发生了崩溃），已舍弃</translation>
    </message>
    <message>
        <source>cannot write the result: %1</source>
        <translation>无法写入结果：%1</translation>
    </message>
    <message>
        <source>the filter did not run: %1</source>
        <translation>滤波器未运行：%1</translation>
    </message>
    <message>
        <source>final: pass %1 of %1, at the fixed point (last change %2 sigma)</source>
        <translation>最终：第 %1 遍（共 %1 遍），已到达不动点（最后一次改变 %2 σ）</translation>
    </message>
    <message>
        <source>final: pass %1, no fixed point (last change %2 sigma)</source>
        <translation>最终：第 %1 遍，未到达不动点（最后一次改变 %2 σ）</translation>
    </message>
    <message>
        <source>; model mismatch: sigmas inflated by %1</source>
        <translation>；模型失配：σ 放大 %1 倍</translation>
    </message>
    <message>
        <source>live, on the spec&apos;s prior</source>
        <translation>实时，基于规格的先验</translation>
    </message>
    <message>
        <source>Plan failed: %1.</source>
        <translation>规划失败：%1。</translation>
    </message>
    <message>
        <source>stopped early, without a partial result: %1</source>
        <translation>提前停止，没有部分结果：%1</translation>
    </message>
    <message>
        <source>IMU calibration report, partial: the session was stopped at %1 s</source>
        <translation>IMU 标定报告（部分结果：会话在 %1 s 时停止）</translation>
    </message>
    <message>
        <source>cannot plan from here: the filter does not run; the session goes on with the plan so far</source>
        <translation>无法从当前位置规划：滤波器未运行；会话按现有计划继续</translation>
    </message>
    <message>
        <source>cannot plan from here: %1</source>
        <translation>无法从当前位置规划：%1</translation>
    </message>
    <message numerus="yes">
        <source>%1; %n new segments</source>
        <translation>
            <numerusform>%1；%n 个新段</numerusform>
        </translation>
    </message>
    <message>
        <source>%1; no samples for %2 s</source>
        <translation>%1；已有 %2 s 没有样本</translation>
    </message>
    <message>
        <source>the live filter failed: %1. The session stops: its samples are kept, and the result on them is partial</source>
        <translation>实时滤波器失败：%1。会话停止：其样本被保留，基于这些样本的结果为部分结果</translation>
    </message>
    <message>
        <source>not observable in this session: %1 (their estimates stay near the prior, and &apos;imucal apply&apos; refuses them without --allow-unobservable)</source>
        <translation>本次会话中不可观测：%1（其估计值停留在先验附近；不加 --allow-unobservable 时 “imucal apply” 拒绝使用它们）</translation>
    </message>
    <message>
        <source>%1. The session stops: its samples are kept, and the result on them is partial</source>
        <translation>%1。会话停止：其样本被保留，基于这些样本的结果为部分结果</translation>
    </message>
    <message>
        <source>cannot replay %1: %2</source>
        <translation>无法回放 %1：%2</translation>
    </message>
    <message>
        <source>the last session&apos;s samples</source>
        <translation>上一会话的采样</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::SimulatedSource</name>
    <message>
        <source>simulated IMU, as fast as possible</source>
        <translation>仿真 IMU，尽可能快</translation>
    </message>
    <message>
        <source>simulated IMU, %1× real time</source>
        <translation>仿真 IMU，%1 倍实时</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::SourcePanel</name>
    <message>
        <source>Simulated IMU</source>
        <translation>仿真 IMU</translation>
    </message>
    <message>
        <source>Replay a log file</source>
        <translation>回放记录文件</translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation>串口</translation>
    </message>
    <message>
        <source>%1× real time</source>
        <translation>%1 倍实时</translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>尽可能快</translation>
    </message>
    <message>
        <source>IMU log (CSV)</source>
        <translation>IMU 记录（CSV）</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>种子</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>端口</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>波特率</translation>
    </message>
    <message>
        <source>Data source</source>
        <translation>数据源</translation>
    </message>
    <message>
        <source>Replay a log</source>
        <translation>回放记录</translation>
    </message>
    <message>
        <source>for the simulated IMU and a replay; a serial unit runs in real time</source>
        <translation>用于仿真 IMU 和回放；串口器件按实时运行</translation>
    </message>
    <message>
        <source>Pace</source>
        <translation>节奏</translation>
    </message>
    <message>
        <source>Import…</source>
        <translation>导入…</translation>
    </message>
    <message>
        <source>Read a log that other software wrote: say what its columns are, their units and the rate; the spec&apos;s log section follows</source>
        <translation>读取其他软件写的日志：说明各列的含义、单位和采样率；规格的日志部分随之写好</translation>
    </message>
    <message>
        <source>Each session writes a folder here: its spec, plan, raw samples, result and report</source>
        <translation>每个会话在这里写一个文件夹：规格、计划、原始采样、结果和报告</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>选择…</translation>
    </message>
    <message>
        <source>Where session folders go</source>
        <translation>会话文件夹的位置</translation>
    </message>
    <message>
        <source>Session folders</source>
        <translation>会话文件夹</translation>
    </message>
    <message>
        <source>IMU logs (*.csv *.txt *.db3);;All files (*)</source>
        <translation>IMU 记录 (*.csv *.txt *.db3);;所有文件 (*)</translation>
    </message>
</context>
<context>
    <name>imucal::workbench::VerdictBanner</name>
    <message>
        <source>No results yet</source>
        <translation>尚无结果</translation>
    </message>
    <message>
        <source>Running: %1 of %2 terms at target</source>
        <translation>运行中：%2 项中 %1 项达到目标</translation>
    </message>
    <message>
        <source>%1, weakest %2</source>
        <translation>%1，最弱 %2</translation>
    </message>
    <message>
        <source>beyond 3σ of truth: %1</source>
        <translation>超出真值 3σ：%1</translation>
    </message>
    <message>
        <source>Below target: %1</source>
        <translation>未达目标：%1</translation>
    </message>
    <message>
        <source>partial: the session was stopped before the plan&apos;s end</source>
        <translation>部分结果：会话在计划结束前停止</translation>
    </message>
    <message>
        <source>Not calibrated: the filter diverged</source>
        <translation>未标定：滤波器发散</translation>
    </message>
    <message>
        <source>the model does not fit</source>
        <translation>模型不符</translation>
    </message>
    <message>
        <source>Not calibrated: %1 of %2 terms below target, weakest %3</source>
        <translation>未标定：%2 项中 %1 项未达目标，最弱 %3</translation>
    </message>
    <message>
        <source>Model does not fit: every σ inflated by %1; %2 of %3 terms at target</source>
        <translation>模型不符：所有 σ 放大 %1 倍；%3 项中 %2 项达到目标</translation>
    </message>
    <message>
        <source>Calibrated: %1 of %2 terms at target</source>
        <translation>已标定：%2 项中 %1 项达到目标</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <translation>%1；%2</translation>
    </message>
    <message>
        <source>Not converged: the passes reached no fixed point (the last moved a term by %1 σ)</source>
        <translation>未收敛：迭代未达到不动点（最后一次使某项改变了 %1 σ）</translation>
    </message>
</context>
</TS>
