<?xml version='1.0' encoding='utf-8'?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>QObject</name>
    <message>
        <source>Attitude error φ</source>
        <translation>Attitude error φ</translation>
    </message>
    <message>
        <source>Velocity error δV</source>
        <translation>Velocity error δV</translation>
    </message>
    <message>
        <source>Gyro drift ε</source>
        <translation>Gyro drift ε</translation>
    </message>
    <message>
        <source>Accelerometer bias ∇</source>
        <translation>Accelerometer bias ∇</translation>
    </message>
    <message>
        <source>Installation error α</source>
        <translation>Installation error α</translation>
    </message>
    <message>
        <source>%1: unknown format "%2" (expected png, pdf or svg)</source>
        <translation>%1: unknown format "%2" (expected png, pdf or svg)</translation>
    </message>
    <message>
        <source>%1: could not write the file</source>
        <translation>%1: could not write the file</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>&lt;h1&gt;StarCal calibration report&lt;/h1&gt;&lt;p&gt;Scenario &lt;b&gt;%1&lt;/b&gt; — %2&lt;br&gt;Generated %3&lt;/p&gt;</source>
        <translation>&lt;h1&gt;StarCal calibration report&lt;/h1&gt;&lt;p&gt;Scenario &lt;b&gt;%1&lt;/b&gt; — %2&lt;br&gt;Generated %3&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Scenario&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Scenario&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>Site (lon, lat, height)</source>
        <translation>Site (lon, lat, height)</translation>
    </message>
    <message>
        <source>Epoch (UTC)</source>
        <translation>Epoch (UTC)</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <source>IMU rate</source>
        <translation>IMU rate</translation>
    </message>
    <message>
        <source>Gyro bias</source>
        <translation>Gyro bias</translation>
    </message>
    <message>
        <source>Gyro ARW</source>
        <translation>Gyro ARW</translation>
    </message>
    <message>
        <source>Accelerometer bias</source>
        <translation>Accelerometer bias</translation>
    </message>
    <message>
        <source>Accelerometer VRW</source>
        <translation>Accelerometer VRW</translation>
    </message>
    <message>
        <source>Star sensor field</source>
        <translation>Star sensor field</translation>
    </message>
    <message>
        <source>Star noise (3σ)</source>
        <translation>Star noise (3σ)</translation>
    </message>
    <message>
        <source>Initial misalignment</source>
        <translation>Initial misalignment</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Plan&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Plan&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Type</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Axis</translation>
    </message>
    <message>
        <source>Rate [°/s]</source>
        <translation>Rate [°/s]</translation>
    </message>
    <message>
        <source>Start [s]</source>
        <translation>Start [s]</translation>
    </message>
    <message>
        <source>End [s]</source>
        <translation>End [s]</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Label</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Final estimates (t = %1 s%2)&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Final estimates (t = %1 s%2)&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>, stopped</source>
        <translation>, stopped</translation>
    </message>
    <message>
        <source>State</source>
        <translation>State</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>Estimate</translation>
    </message>
    <message>
        <source>Truth</source>
        <translation>Truth</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Error</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unit</translation>
    </message>
    <message>
        <source>&lt;p&gt;Stars used %1, rejected %2, velocity updates %3.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Stars used %1, rejected %2, velocity updates %3.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;Least-squares α baseline: %1 arcsec (%2 stars).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Least-squares α baseline: %1 arcsec (%2 stars).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Final estimates&lt;/h2&gt;&lt;p&gt;No run yet.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Final estimates&lt;/h2&gt;&lt;p&gt;No run yet.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Plan checks&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Plan checks&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;No observability analysis available.&lt;/p&gt;</source>
        <translation>&lt;p&gt;No observability analysis available.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;No findings. Final rank %1 of 15.&lt;/p&gt;</source>
        <translation>&lt;p&gt;No findings. Final rank %1 of 15.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Plots&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Plots&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>StarCal calibration report</source>
        <translation>StarCal calibration report</translation>
    </message>
    <message>
        <source>%1: could not write the report</source>
        <translation>%1: could not write the report</translation>
    </message>
</context>
<context>
    <name>starcal::gui::FinalTable</name>
    <message>
        <source>&lt;b&gt;Final estimates&lt;/b&gt;</source>
        <translation>&lt;b&gt;Final estimates&lt;/b&gt;</translation>
    </message>
    <message>
        <source>State</source>
        <translation>State</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>Estimate</translation>
    </message>
    <message>
        <source>Truth</source>
        <translation>Truth</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Error</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unit</translation>
    </message>
    <message>
        <source>&lt;b&gt;Estimates when stopped at t = %1 s&lt;/b&gt;</source>
        <translation>&lt;b&gt;Estimates when stopped at t = %1 s&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Final estimates (t = %1 s)&lt;/b&gt;</source>
        <translation>&lt;b&gt;Final estimates (t = %1 s)&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Estimate (t = %1 s)</source>
        <translation>Estimate (t = %1 s)</translation>
    </message>
</context>
<context>
    <name>starcal::gui::InnovationPlot</name>
    <message>
        <source>Star innovations</source>
        <translation>Star innovations</translation>
    </message>
    <message>
        <source>innovation [arcsec]</source>
        <translation>innovation [arcsec]</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>time [s]</translation>
    </message>
    <message>
        <source>NIS [-]</source>
        <translation>NIS [-]</translation>
    </message>
    <message>
        <source>x (accepted)</source>
        <translation>x (accepted)</translation>
    </message>
    <message>
        <source>y (accepted)</source>
        <translation>y (accepted)</translation>
    </message>
    <message>
        <source>NIS accepted</source>
        <translation>NIS accepted</translation>
    </message>
    <message>
        <source>NIS rejected</source>
        <translation>NIS rejected</translation>
    </message>
</context>
<context>
    <name>starcal::gui::MainWindow</name>
    <message>
        <source>Idle</source>
        <translation>Idle</translation>
    </message>
    <message>
        <source>Run refused: %1</source>
        <translation>Run refused: %1</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
    <message>
        <source>Estimation</source>
        <translation>Estimation</translation>
    </message>
    <message>
        <source>Innovations &amp;&amp; stars</source>
        <translation>Innovations &amp;&amp; stars</translation>
    </message>
    <message>
        <source>Observability</source>
        <translation>Observability</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>Scenario</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>New from &amp;preset</source>
        <translation>New from &amp;preset</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Open…</translation>
    </message>
    <message>
        <source>Open scenario or plan</source>
        <translation>Open scenario or plan</translation>
    </message>
    <message>
        <source>JSON files (*.json)</source>
        <translation>JSON files (*.json)</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Open &amp;recent</translation>
    </message>
    <message>
        <source>&amp;Save scenario</source>
        <translation>&amp;Save scenario</translation>
    </message>
    <message>
        <source>Save scenario</source>
        <translation>Save scenario</translation>
    </message>
    <message>
        <source>Save scenario &amp;as…</source>
        <translation>Save scenario &amp;as…</translation>
    </message>
    <message>
        <source>Save &amp;plan as…</source>
        <translation>Save &amp;plan as…</translation>
    </message>
    <message>
        <source>Save plan</source>
        <translation>Save plan</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Export</translation>
    </message>
    <message>
        <source>Calibration &amp;report (PDF)…</source>
        <translation>Calibration &amp;report (PDF)…</translation>
    </message>
    <message>
        <source>Calibration report</source>
        <translation>Calibration report</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>PDF files (*.pdf)</translation>
    </message>
    <message>
        <source>Time series (&amp;CSV)…</source>
        <translation>Time series (&amp;CSV)…</translation>
    </message>
    <message>
        <source>Time series</source>
        <translation>Time series</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV files (*.csv)</translation>
    </message>
    <message>
        <source>All &amp;plots (PNG, PDF, SVG)…</source>
        <translation>All &amp;plots (PNG, PDF, SVG)…</translation>
    </message>
    <message>
        <source>Folder for the plots</source>
        <translation>Folder for the plots</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) written to %1</source>
        <translation><numerusform>%n file written to %1</numerusform><numerusform>%n files written to %1</numerusform></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Edit</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Run</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Start</translation>
    </message>
    <message>
        <source>&amp;Pause / resume</source>
        <translation>&amp;Pause / resume</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>S&amp;top</translation>
    </message>
    <message>
        <source>&amp;Monte Carlo…</source>
        <translation>&amp;Monte Carlo…</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <source>&amp;Estimate vs truth (instead of error ±3σ)</source>
        <translation>&amp;Estimate vs truth (instead of error ±3σ)</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Settings</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <source>The language changes at the next start.</source>
        <translation>The language changes at the next start.</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <source>&amp;About StarCal</source>
        <translation>&amp;About StarCal</translation>
    </message>
    <message>
        <source>About StarCal</source>
        <translation>About StarCal</translation>
    </message>
    <message>
        <source>&lt;b&gt;StarCal&lt;/b&gt; %1&lt;br&gt;Calibration of a strapdown INS with a star sensor: the 15-state Kalman filter of Xu et al. (2022).</source>
        <translation>&lt;b&gt;StarCal&lt;/b&gt; %1&lt;br&gt;Calibration of a strapdown INS with a star sensor: the 15-state Kalman filter of Xu et al. (2022).</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Unsaved changes</translation>
    </message>
    <message>
        <source>The scenario has changes. Discard them?</source>
        <translation>The scenario has changes. Discard them?</translation>
    </message>
    <message>
        <source>Plan loaded from %1</source>
        <translation>Plan loaded from %1</translation>
    </message>
    <message>
        <source>Scenario loaded from %1</source>
        <translation>Scenario loaded from %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <source>the plan is invalid: %1</source>
        <translation>the plan is invalid: %1</translation>
    </message>
    <message>
        <source>StarCal</source>
        <translation>StarCal</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>Cannot start: %1</translation>
    </message>
    <message>
        <source>Run stopped at t = %1 s</source>
        <translation>Run stopped at t = %1 s</translation>
    </message>
    <message>
        <source>Run finished: %1 s, %2 stars used, %3 rejected</source>
        <translation>Run finished: %1 s, %2 stars used, %3 rejected</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Paused</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Running</translation>
    </message>
    <message>
        <source>Export plot…</source>
        <translation>Export plot…</translation>
    </message>
    <message>
        <source>Fit data</source>
        <translation>Fit data</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Export plot</translation>
    </message>
    <message>
        <source>PNG image (*.png);;PDF document (*.pdf);;SVG drawing (*.svg)</source>
        <translation>PNG image (*.png);;PDF document (*.pdf);;SVG drawing (*.svg)</translation>
    </message>
    <message>
        <source>no run to export yet</source>
        <translation>no run to export yet</translation>
    </message>
    <message>
        <source>Running: %1 %, %2 s left</source>
        <translation>Running: %1 %, %2 s left</translation>
    </message>
    <message>
        <source>Running: %1 %</source>
        <translation>Running: %1 %</translation>
    </message>
</context>
<context>
    <name>starcal::gui::MonteCarloWindow</name>
    <message>
        <source>StarCal — Monte Carlo</source>
        <translation>StarCal — Monte Carlo</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Export CSV…</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>Scenario</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Runs</translation>
    </message>
    <message>
        <source>Threads</source>
        <translation>Threads</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <source>State</source>
        <translation>State</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unit</translation>
    </message>
    <message>
        <source>Mean error</source>
        <translation>Mean error</translation>
    </message>
    <message>
        <source>Std</source>
        <translation>Std</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <source>Filter σ</source>
        <translation>Filter σ</translation>
    </message>
    <message>
        <source>NEES</source>
        <translation>NEES</translation>
    </message>
    <message>
        <source>Within 3σ</source>
        <translation>Within 3σ</translation>
    </message>
    <message>
        <source>NEES: mean of error²/σ² over the runs (1 when the filter's σ is right).</source>
        <translation>NEES: mean of error²/σ² over the runs (1 when the filter's σ is right).</translation>
    </message>
    <message>
        <source>Histogram of the final error of</source>
        <translation>Histogram of the final error of</translation>
    </message>
    <message>
        <source>%1 of %2 runs</source>
        <translation>%1 of %2 runs</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;Failed: %1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;Failed: %1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>Running…</source>
        <translation>Running…</translation>
    </message>
    <message>
        <source>Cancelled after %1 runs</source>
        <translation>Cancelled after %1 runs</translation>
    </message>
    <message>
        <source>%1 runs</source>
        <translation>%1 runs</translation>
    </message>
    <message>
        <source>, %1 thread(s), %2 s</source>
        <translation>, %1 threads, %2 s</translation>
    </message>
    <message>
        <source>final error %1 [%2]</source>
        <translation>final error %1 [%2]</translation>
    </message>
    <message>
        <source>runs</source>
        <translation>runs</translation>
    </message>
    <message>
        <source>N(0, filter σ²)</source>
        <translation>N(0, filter σ²)</translation>
    </message>
    <message>
        <source>Export Monte Carlo runs</source>
        <translation>Export Monte Carlo runs</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV files (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export failed</translation>
    </message>
</context>
<context>
    <name>starcal::gui::ObservabilityPanel</name>
    <message>
        <source>State</source>
        <translation>State</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unit</translation>
    </message>
    <message>
        <source>Predicted σ</source>
        <translation>Predicted σ</translation>
    </message>
    <message>
        <source>Degree</source>
        <translation>Degree</translation>
    </message>
    <message>
        <source>&lt;b&gt;Predicted final σ&lt;/b&gt; (covariance only)</source>
        <translation>&lt;b&gt;Predicted final σ&lt;/b&gt; (covariance only)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Plan checks&lt;/b&gt;</source>
        <translation>&lt;b&gt;Plan checks&lt;/b&gt;</translation>
    </message>
    <message>
        <source>No analysis yet.</source>
        <translation>No analysis yet.</translation>
    </message>
    <message>
        <source>Analysing the plan…</source>
        <translation>Analysing the plan…</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;Observability: %1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;Observability: %1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>Segment %1: </source>
        <translation>Segment %1: </translation>
    </message>
    <message>
        <source>No findings.</source>
        <translation>No findings.</translation>
    </message>
    <message>
        <source>Rank %1 of 15 at the end of the plan (%2 s), %3 weak direction(s).</source>
        <translation>Rank %1 of 15 at the end of the plan (%2 s), %3 weak directions.</translation>
    </message>
</context>
<context>
    <name>starcal::gui::ObservabilityPlot</name>
    <message>
        <source>All states</source>
        <translation>All states</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>Show:</translation>
    </message>
    <message>
        <source>Predicted observability degree</source>
        <translation>Predicted observability degree</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>time [s]</translation>
    </message>
    <message>
        <source>degree √(P0/P) [-]</source>
        <translation>degree √(P0/P) [-]</translation>
    </message>
</context>
<context>
    <name>starcal::gui::ObservabilityWorker</name>
    <message>
        <source>the observability analysis is not part of this build of the core</source>
        <translation>the observability analysis is not part of this build of the core</translation>
    </message>
</context>
<context>
    <name>starcal::gui::PlanEditor</name>
    <message>
        <source>+ Hold</source>
        <translation>+ Hold</translation>
    </message>
    <message>
        <source>Add a hold after the selected segment</source>
        <translation>Add a hold after the selected segment</translation>
    </message>
    <message>
        <source>+ Rotate</source>
        <translation>+ Rotate</translation>
    </message>
    <message>
        <source>Add a rotation about a body axis</source>
        <translation>Add a rotation about a body axis</translation>
    </message>
    <message>
        <source>+ Rotate to</source>
        <translation>+ Rotate to</translation>
    </message>
    <message>
        <source>Add a slew to a target attitude</source>
        <translation>Add a slew to a target attitude</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Duplicate</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Remove</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Up</translation>
    </message>
    <message>
        <source>Move the selected segment up</source>
        <translation>Move the selected segment up</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>Down</translation>
    </message>
    <message>
        <source>Move the selected segment down</source>
        <translation>Move the selected segment down</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Undo</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Redo</translation>
    </message>
    <message>
        <source>Initial attitude:</source>
        <translation>Initial attitude:</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>pitch</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>roll</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>yaw</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;Refused: %1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;Refused: %1&lt;/span&gt;</translation>
    </message>
    <message numerus="yes">
        <source>&lt;span style='color:#006000'&gt;Valid plan: %n segment(s), %1 s.&lt;/span&gt;</source>
        <translation><numerusform>&lt;span style='color:#006000'&gt;Valid plan: %n segment, %1 s.&lt;/span&gt;</numerusform><numerusform>&lt;span style='color:#006000'&gt;Valid plan: %n segments, %1 s.&lt;/span&gt;</numerusform></translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;Invalid plan: %1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;Invalid plan: %1&lt;/span&gt;</translation>
    </message>
</context>
<context>
    <name>starcal::gui::PlanModel</name>
    <message>
        <source>hold</source>
        <translation>hold</translation>
    </message>
    <message>
        <source>rotate</source>
        <translation>rotate</translation>
    </message>
    <message>
        <source>rotate to</source>
        <translation>rotate to</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Type</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Axis</translation>
    </message>
    <message>
        <source>Rate [°/s]</source>
        <translation>Rate [°/s]</translation>
    </message>
    <message>
        <source>Duration [s]</source>
        <translation>Duration [s]</translation>
    </message>
    <message>
        <source>Angle [°]</source>
        <translation>Angle [°]</translation>
    </message>
    <message>
        <source>Until [s]</source>
        <translation>Until [s]</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Label</translation>
    </message>
    <message>
        <source>Start [s]</source>
        <translation>Start [s]</translation>
    </message>
    <message>
        <source>End [s]</source>
        <translation>End [s]</translation>
    </message>
    <message>
        <source>End attitude p, r, y [°]</source>
        <translation>End attitude p, r, y [°]</translation>
    </message>
    <message>
        <source>max %1</source>
        <translation>max %1</translation>
    </message>
    <message>
        <source>computed from the plan</source>
        <translation>computed from the plan</translation>
    </message>
    <message>
        <source>type: expected hold, rotate or rotate_to</source>
        <translation>type: expected hold, rotate or rotate_to</translation>
    </message>
    <message>
        <source>Change segment type</source>
        <translation>Change segment type</translation>
    </message>
    <message>
        <source>axis: expected x, y or z</source>
        <translation>axis: expected x, y or z</translation>
    </message>
    <message>
        <source>Change axis</source>
        <translation>Change axis</translation>
    </message>
    <message>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <source>rate: expected a number in deg/s</source>
        <translation>rate: expected a number in deg/s</translation>
    </message>
    <message>
        <source>rate: expected a non-zero rate in deg/s</source>
        <translation>rate: expected a non-zero rate in deg/s</translation>
    </message>
    <message>
        <source>max rate: expected a positive rate in deg/s</source>
        <translation>max rate: expected a positive rate in deg/s</translation>
    </message>
    <message>
        <source>Change rate</source>
        <translation>Change rate</translation>
    </message>
    <message>
        <source>duration: expected a positive number of seconds</source>
        <translation>duration: expected a positive number of seconds</translation>
    </message>
    <message>
        <source>Change duration</source>
        <translation>Change duration</translation>
    </message>
    <message>
        <source>angle: expected a non-zero angle in deg</source>
        <translation>angle: expected a non-zero angle in deg</translation>
    </message>
    <message>
        <source>Change angle</source>
        <translation>Change angle</translation>
    </message>
    <message>
        <source>until: expected an end time in s</source>
        <translation>until: expected an end time in s</translation>
    </message>
    <message>
        <source>Change end time</source>
        <translation>Change end time</translation>
    </message>
    <message>
        <source>Change label</source>
        <translation>Change label</translation>
    </message>
    <message>
        <source>attitude: expected pitch, roll, yaw in deg</source>
        <translation>attitude: expected pitch, roll, yaw in deg</translation>
    </message>
    <message>
        <source>Change target attitude</source>
        <translation>Change target attitude</translation>
    </message>
    <message>
        <source>Add segment</source>
        <translation>Add segment</translation>
    </message>
    <message>
        <source>Duplicate segment</source>
        <translation>Duplicate segment</translation>
    </message>
    <message>
        <source>Remove segment</source>
        <translation>Remove segment</translation>
    </message>
    <message>
        <source>Move segment up</source>
        <translation>Move segment up</translation>
    </message>
    <message>
        <source>Move segment down</source>
        <translation>Move segment down</translation>
    </message>
    <message>
        <source>Change initial attitude</source>
        <translation>Change initial attitude</translation>
    </message>
    <message>
        <source>point at</source>
        <translation>point at</translation>
    </message>
    <message>
        <source>→ star %1</source>
        <translation>→ star %1</translation>
    </message>
</context>
<context>
    <name>starcal::gui::PlanTimeline</name>
    <message>
        <source>time [s]</source>
        <translation>time [s]</translation>
    </message>
    <message>
        <source>attitude [°]</source>
        <translation>attitude [°]</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>pitch</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>roll</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>yaw</translation>
    </message>
</context>
<context>
    <name>starcal::gui::RunPanel</name>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stop</translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>as fast as possible</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>Idle</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <source>simulation</source>
        <translation>simulation</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Speed</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Resume</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>&lt; 1 s</source>
        <translation>&lt; 1 s</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Paused</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Running</translation>
    </message>
    <message>
        <source>%p % — t = %1 / %2 s, time left %3</source>
        <translation>%p % — t = %1 / %2 s, time left %3</translation>
    </message>
</context>
<context>
    <name>starcal::gui::ScenarioForm</name>
    <message>
        <source>General</source>
        <translation>General</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Epoch (UTC)</source>
        <translation>Epoch (UTC)</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <source>fixed (the stated errors)</source>
        <translation>fixed (the stated errors)</translation>
    </message>
    <message>
        <source>drawn per run from N(0, stated²)</source>
        <translation>drawn per run from N(0, stated²)</translation>
    </message>
    <message>
        <source>Truth</source>
        <translation>Truth</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>Site</translation>
    </message>
    <message>
        <source>Longitude</source>
        <translation>Longitude</translation>
    </message>
    <message>
        <source>east positive</source>
        <translation>east positive</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>Latitude</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Height</translation>
    </message>
    <message>
        <source>above the ellipsoid</source>
        <translation>above the ellipsoid</translation>
    </message>
    <message>
        <source>IMU</source>
        <translation>IMU</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Rate</translation>
    </message>
    <message>
        <source>Gyro bias ε</source>
        <translation>Gyro bias ε</translation>
    </message>
    <message>
        <source>Gyro ARW</source>
        <translation>Gyro ARW</translation>
    </message>
    <message>
        <source>Accel bias ∇</source>
        <translation>Accel bias ∇</translation>
    </message>
    <message>
        <source>Accel VRW</source>
        <translation>Accel VRW</translation>
    </message>
    <message>
        <source>Star sensor</source>
        <translation>Star sensor</translation>
    </message>
    <message>
        <source>Field width</source>
        <translation>Field width</translation>
    </message>
    <message>
        <source>Field height</source>
        <translation>Field height</translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation>Frame rate</translation>
    </message>
    <message>
        <source>New star every</source>
        <translation>New star every</translation>
    </message>
    <message>
        <source>Installation α</source>
        <translation>Installation α</translation>
    </message>
    <message>
        <source>Noise x (3σ)</source>
        <translation>Noise x (3σ)</translation>
    </message>
    <message>
        <source>Noise y (3σ)</source>
        <translation>Noise y (3σ)</translation>
    </message>
    <message>
        <source>synthetic (random in the field)</source>
        <translation>synthetic (random in the field)</translation>
    </message>
    <message>
        <source>boresight (near the centre)</source>
        <translation>boresight (near the centre)</translation>
    </message>
    <message>
        <source>catalogue stars</source>
        <translation>catalogue stars</translation>
    </message>
    <message>
        <source>Stars</source>
        <translation>Stars</translation>
    </message>
    <message>
        <source>Boresight radius</source>
        <translation>Boresight radius</translation>
    </message>
    <message>
        <source>Stars per frame</source>
        <translation>Stars per frame</translation>
    </message>
    <message>
        <source>Catalogue file</source>
        <translation>Catalogue file</translation>
    </message>
    <message>
        <source>Magnitude limit</source>
        <translation>Magnitude limit</translation>
    </message>
    <message>
        <source>mag</source>
        <translation>mag</translation>
    </message>
    <message>
        <source>Initial misalignment and references</source>
        <translation>Initial misalignment and references</translation>
    </message>
    <message>
        <source>Misalignment φ</source>
        <translation>Misalignment φ</translation>
    </message>
    <message>
        <source>Zero-velocity interval</source>
        <translation>Zero-velocity interval</translation>
    </message>
    <message>
        <source>Zero-velocity σ</source>
        <translation>Zero-velocity σ</translation>
    </message>
    <message>
        <source>Filter</source>
        <translation>Filter</translation>
    </message>
    <message>
        <source>relinearized (exact installation)</source>
        <translation>relinearized (exact installation)</translation>
    </message>
    <message>
        <source>paper linear (eqs. 8-10)</source>
        <translation>paper linear (eqs. 8-10)</translation>
    </message>
    <message>
        <source>Star model</source>
        <translation>Star model</translation>
    </message>
    <message>
        <source>printed sign of M1</source>
        <translation>printed sign of M1</translation>
    </message>
    <message>
        <source>Covariance interval</source>
        <translation>Covariance interval</translation>
    </message>
    <message>
        <source>Innovation gate</source>
        <translation>Innovation gate</translation>
    </message>
    <message>
        <source>χ² (0 = off)</source>
        <translation>χ² (0 = off)</translation>
    </message>
    <message>
        <source>also run the least-squares α baseline</source>
        <translation>also run the least-squares α baseline</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
</context>
<context>
    <name>starcal::gui::StarFieldView</name>
    <message>
        <source>Star sensor field</source>
        <translation>Star sensor field</translation>
    </message>
    <message>
        <source>s-x angle [deg]</source>
        <translation>s-x angle [deg]</translation>
    </message>
    <message>
        <source>s-y angle [deg]</source>
        <translation>s-y angle [deg]</translation>
    </message>
    <message>
        <source>current star</source>
        <translation>current star</translation>
    </message>
</context>
<context>
    <name>starcal::gui::TimePlot</name>
    <message>
        <source>time [s]</source>
        <translation>time [s]</translation>
    </message>
    <message>
        <source>%1 error</source>
        <translation>%1 error</translation>
    </message>
    <message>
        <source>±3σ %1</source>
        <translation>±3σ %1</translation>
    </message>
    <message>
        <source>%1 estimate</source>
        <translation>%1 estimate</translation>
    </message>
    <message>
        <source>%1 truth</source>
        <translation>%1 truth</translation>
    </message>
    <message>
        <source>error [%1]</source>
        <translation>error [%1]</translation>
    </message>
    <message>
        <source>value [%1]</source>
        <translation>value [%1]</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <source>  (truth %1)</source>
        <translation>  (truth %1)</translation>
    </message>
</context>
</TS>