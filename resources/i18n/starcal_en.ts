<?xml version='1.0' encoding='utf-8'?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>Budget</name>
    <message>
        <source>catalogue position of the stars</source>
        <translation>catalogue position of the stars</translation>
    </message>
    <message>
        <source>time offset star minus IMU</source>
        <translation>time offset star minus IMU</translation>
    </message>
    <message>
        <source>time reference (UTC of the data)</source>
        <translation>time reference (UTC of the data)</translation>
    </message>
    <message>
        <source>clock fits of the time tags</source>
        <translation>clock fits of the time tags</translation>
    </message>
    <message>
        <source>star time rounded to the IMU sample</source>
        <translation>star time rounded to the IMU sample</translation>
    </message>
    <message>
        <source>refraction model</source>
        <translation>refraction model</translation>
    </message>
    <message>
        <source>star sensor calibration (plate scale)</source>
        <translation>star sensor calibration (plate scale)</translation>
    </message>
    <message>
        <source>site latitude</source>
        <translation>site latitude</translation>
    </message>
    <message>
        <source>site longitude</source>
        <translation>site longitude</translation>
    </message>
    <message>
        <source>site height</source>
        <translation>site height</translation>
    </message>
    <message>
        <source>local gravity</source>
        <translation>local gravity</translation>
    </message>
    <message>
        <source>held by the filter</source>
        <translation>held by the filter</translation>
    </message>
    <message>
        <source>not applicable</source>
        <translation>not applicable</translation>
    </message>
    <message>
        <source>central difference</source>
        <translation>central difference</translation>
    </message>
</context>
<context>
    <name>Lessons</name>
    <message>
        <source>Which turn makes which state observable</source>
        <translation>Which turn makes which state observable</translation>
    </message>
    <message>
        <source>Hold only</source>
        <translation>Hold only</translation>
    </message>
    <message>
        <source>One turn about the boresight</source>
        <translation>One turn about the boresight</translation>
    </message>
    <message>
        <source>One turn about another axis</source>
        <translation>One turn about another axis</translation>
    </message>
    <message>
        <source>Two axes</source>
        <translation>Two axes</translation>
    </message>
    <message>
        <source>From the paper's plan to a designed one</source>
        <translation>From the paper's plan to a designed one</translation>
    </message>
    <message>
        <source>The paper plan</source>
        <translation>The paper plan</translation>
    </message>
    <message>
        <source>The paper's plan (Table 1, group 1) turns 90° in heading, then rolls +45° and back, in 1000 s: α ends near 0.7″, 0.2″ and 1.3″, the reference for the next steps.</source>
        <translation>The paper's plan (Table 1, group 1) turns 90° in heading, then rolls +45° and back, in 1000 s: α ends near 0.7″, 0.2″ and 1.3″, the reference for the next steps.</translation>
    </message>
    <message>
        <source>A narrow field</source>
        <translation>A narrow field</translation>
    </message>
    <message>
        <source>The designed plan</source>
        <translation>The designed plan</translation>
    </message>
    <message>
        <source>The plan optimizer (Run &gt; Design plan) asked for 3″ on every α finds a plan of about 100 s that meets it, ten times shorter than the paper's.</source>
        <translation>The plan optimizer (Run &gt; Design plan) asked for 3″ on every α finds a plan of about 100 s that meets it, ten times shorter than the paper's.</translation>
    </message>
    <message>
        <source>Held still, the star sensor sees only the sum of the installation error α and the attitude error φ: nothing tells αz from the heading error φU, and αz ends near 140″ after 1000 s.</source>
        <translation>Held still, the star sensor sees only the sum of the installation error α and the attitude error φ: nothing tells αz from the heading error φU, and αz ends near 140″ after 1000 s.</translation>
    </message>
    <message>
        <source>A 90° heading turn about the boresight separates αx and αy from the tilt (below 1″), but a turn about the boresight cannot reveal αz: it stays near 130″.</source>
        <translation>A 90° heading turn about the boresight separates αx and αy from the tilt (below 1″), but a turn about the boresight cannot reveal αz: it stays near 130″.</translation>
    </message>
    <message>
        <source>A 45° roll (about y, across the boresight) makes αz observable (about 1.3″), but with one axis αx stays near 3″ and the accelerometer bias ∇y near 15 µg.</source>
        <translation>A 45° roll (about y, across the boresight) makes αz observable (about 1.3″), but with one axis αx stays near 3″ and the accelerometer bias ∇y near 15 µg.</translation>
    </message>
    <message>
        <source>A heading turn followed by a roll makes every α observable to about 1″ or better, and ∇y falls to about 3 µg: two axes are the minimum.</source>
        <translation>A heading turn followed by a roll makes every α observable to about 1″ or better, and ∇y falls to about 3 µg: two axes are the minimum.</translation>
    </message>
    <message>
        <source>With the same plan and a 1°×1° field the stars sit close to the boresight, so a turn about it moves them little: αz grows from about 1.3″ to about 8.5″.</source>
        <translation>With the same plan and a 1°×1° field the stars sit close to the boresight, so a turn about it moves them little: αz grows from about 1.3″ to about 8.5″.</translation>
    </message>
</context>
<context>
    <name>PlanCheck</name>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>%1 is weakly observable: its uncertainty falls only by a factor %2</source>
        <translation>%1 is weakly observable: its uncertainty falls only by a factor %2</translation>
    </message>
    <message>
        <source>%1 and %2 move together: only their sum is seen (correlation eigenvalue %3)</source>
        <translation>%1 and %2 move together: only their sum is seen (correlation eigenvalue %3)</translation>
    </message>
    <message>
        <source>%1 and %2 move together: only their difference is seen (correlation eigenvalue %3)</source>
        <translation>%1 and %2 move together: only their difference is seen (correlation eigenvalue %3)</translation>
    </message>
    <message>
        <source>%1 move together: only a combination of them is seen (correlation eigenvalue %2)</source>
        <translation>%1 move together: only a combination of them is seen (correlation eigenvalue %2)</translation>
    </message>
    <message>
        <source>alpha_z ends %1 times less certain than alpha_x/alpha_y (%2 arcsec): the stars lie %3 arcsec from the boresight on average, so a turn about the boresight hardly moves them.</source>
        <translation>alpha_z ends %1 times less certain than alpha_x/alpha_y (%2 arcsec): the stars lie %3 arcsec from the boresight on average, so a turn about the boresight hardly moves them.</translation>
    </message>
    <message>
        <source>Choose stars well off the boresight (a few tenths of the field or more), or use a wider field.</source>
        <translation>Choose stars well off the boresight (a few tenths of the field or more), or use a wider field.</translation>
    </message>
    <message>
        <source>The plan has no rotation</source>
        <translation>The plan has no rotation</translation>
    </message>
    <message>
        <source>Every rotation turns about one axis</source>
        <translation>Every rotation turns about one axis</translation>
    </message>
    <message>
        <source>%1: %2.</source>
        <translation>%1: %2.</translation>
    </message>
    <message>
        <source>Add a rotation about a second axis (for example roll 45 deg at 15 deg/s) after the first one.</source>
        <translation>Add a rotation about a second axis (for example roll 45 deg at 15 deg/s) after the first one.</translation>
    </message>
    <message>
        <source>Only %1 distinct star(s) seen: %2.</source>
        <translation>Only %1 distinct stars seen: %2.</translation>
    </message>
    <message>
        <source>Only %1 distinct star(s) seen in the whole plan.</source>
        <translation>Only %1 distinct stars seen in the whole plan.</translation>
    </message>
    <message>
        <source>Sight at least three different stars, at different attitudes.</source>
        <translation>Sight at least three different stars, at different attitudes.</translation>
    </message>
    <message>
        <source>%1 over this plan.</source>
        <translation>%1 over this plan.</translation>
    </message>
    <message>
        <source>Expected for gyro drift under angle random walk (see docs); a longer plan reduces it as 1/sqrt(T).</source>
        <translation>Expected for gyro drift under angle random walk (see docs); a longer plan reduces it as 1/sqrt(T).</translation>
    </message>
    <message>
        <source>%1.</source>
        <translation>%1.</translation>
    </message>
    <message>
        <source>Lengthen the plan, or dwell at a new attitude reached by a rotation about another axis.</source>
        <translation>Lengthen the plan, or dwell at a new attitude reached by a rotation about another axis.</translation>
    </message>
    <message>
        <source>The dwell of segment %1 (%2 s) reduces no uncertainty by even 1 %.</source>
        <translation>The dwell of segment %1 (%2 s) reduces no uncertainty by even 1 %.</translation>
    </message>
    <message>
        <source>Shorten it, or move it to an attitude reached by a rotation about a new axis.</source>
        <translation>Shorten it, or move it to an attitude reached by a rotation about a new axis.</translation>
    </message>
    <message>
        <source>Segment %1 sweeps the boresight at %2 deg/s: a star crosses the %3 deg field in %4 s, faster than the %5 s frame period, so no star is tracked during the turn.</source>
        <translation>Segment %1 sweeps the boresight at %2 deg/s: a star crosses the %3 deg field in %4 s, faster than the %5 s frame period, so no star is tracked during the turn.</translation>
    </message>
    <message>
        <source>Turn slower than %1 deg/s to keep tracking, or accept re-acquisition after the turn.</source>
        <translation>Turn slower than %1 deg/s to keep tracking, or accept re-acquisition after the turn.</translation>
    </message>
    <message>
        <source>%1 reaches %2 %3 (1 sigma), not the requested %4.</source>
        <translation>%1 reaches %2 %3 (1 sigma), not the requested %4.</translation>
    </message>
    <message>
        <source>For a noise-limited state, about %1 s of plan would be needed (%2x longer), or better stars/sensors.</source>
        <translation>For a noise-limited state, about %1 s of plan would be needed (%2x longer), or better stars/sensors.</translation>
    </message>
    <message>
        <source>%1 ends with almost its initial uncertainty (degree %2).</source>
        <translation>%1 ends with almost its initial uncertainty (degree %2).</translation>
    </message>
    <message>
        <source>See the weak directions: the plan does not excite this state.</source>
        <translation>See the weak directions: the plan does not excite this state.</translation>
    </message>
    <message>
        <source>The %1 deg field holds %2 stars brighter than V %3 on average (%4 catalogue stars, %5 per square degree): most pointings see no star; %6 of %7 dwells see no star (segment %8).</source>
        <translation>The %1 deg field holds %2 stars brighter than V %3 on average (%4 catalogue stars, %5 per square degree): most pointings see no star; %6 of %7 dwells see no star (segment %8).</translation>
    </message>
    <message>
        <source>The %1 deg field holds %2 stars brighter than V %3 on average (%4 catalogue stars, %5 per square degree): most pointings see no star; every dwell of the plan sees at least one star.</source>
        <translation>The %1 deg field holds %2 stars brighter than V %3 on average (%4 catalogue stars, %5 per square degree): most pointings see no star; every dwell of the plan sees at least one star.</translation>
    </message>
    <message>
        <source>Use a deeper catalogue (kstars-data's stars.dat, about 126,000 stars to V 9, or stellarium-data's Hipparcos/Tycho files) with a matching magnitude limit, or point_at segments that aim the boresight at bright stars.</source>
        <translation>Use a deeper catalogue (kstars-data's stars.dat, about 126,000 stars to V 9, or stellarium-data's Hipparcos/Tycho files) with a matching magnitude limit, or point_at segments that aim the boresight at bright stars.</translation>
    </message>
    <message>
        <source>alpha_z ends %1 times less certain than alpha_x/alpha_y (%2 arcsec): the stars lie %3 arcsec from the boresight on average (%4 of the half field): as far off as the %5 deg field allows, so a turn about the boresight moves them little.</source>
        <translation>alpha_z ends %1 times less certain than alpha_x/alpha_y (%2 arcsec): the stars lie %3 arcsec from the boresight on average (%4 of the half field): as far off as the %5 deg field allows, so a turn about the boresight moves them little.</translation>
    </message>
    <message>
        <source>Use a wider field: alpha_z's lever arm is the stars' offset from the boresight.</source>
        <translation>Use a wider field: alpha_z's lever arm is the stars' offset from the boresight.</translation>
    </message>
    <message>
        <source>Add rotations about two different axes (for example heading 90 deg, then roll 45 deg at 15 deg/s), each followed by a dwell.</source>
        <translation>Add rotations about two different axes (for example heading 90 deg, then roll 45 deg at 15 deg/s), each followed by a dwell.</translation>
    </message>
</context>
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
        <source>&lt;p&gt;Least-squares α baseline: %1 arcsec (%2 stars).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Least-squares α baseline: %1 arcsec (%2 stars).&lt;/p&gt;</translation>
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
        <source>%1: could not write the report</source>
        <translation>%1: could not write the report</translation>
    </message>
    <message>
        <source>IMU</source>
        <translation>IMU</translation>
    </message>
    <message>
        <source>Stars</source>
        <translation>Stars</translation>
    </message>
    <message>
        <source>Time sync</source>
        <translation>Time sync</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>type 0x%1</source>
        <translation>type 0x%1</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>fail</translation>
    </message>
    <message>
        <source>inconclusive</source>
        <translation>inconclusive</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>warning</translation>
    </message>
    <message>
        <source>info</source>
        <translation>info</translation>
    </message>
    <message>
        <source>%1 (commit %2)</source>
        <translation>%1 (commit %2)</translation>
    </message>
    <message>
        <source>not sent</source>
        <translation>not sent</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Quantity</translation>
    </message>
    <message>
        <source>Place</source>
        <translation>Place</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Operator</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>not given</translation>
    </message>
    <message>
        <source>Estimate [arcsec]</source>
        <translation>Estimate [arcsec]</translation>
    </message>
    <message>
        <source>Estimate [arcmin]</source>
        <translation>Estimate [arcmin]</translation>
    </message>
    <message>
        <source>U (k = 2) [arcsec]</source>
        <translation>U (k = 2) [arcsec]</translation>
    </message>
    <message>
        <source>Verdict:</source>
        <translation>Verdict:</translation>
    </message>
    <message>
        <source>&lt;p class='small'&gt;Stars used %1, rejected %2; velocity updates %3.&lt;/p&gt;</source>
        <translation>&lt;p class='small'&gt;Stars used %1, rejected %2; velocity updates %3.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <source>replay of a recording</source>
        <translation>replay of a recording</translation>
    </message>
    <message>
        <source>File</source>
        <translation>File</translation>
    </message>
    <message>
        <source>SHA-256</source>
        <translation>SHA-256</translation>
    </message>
    <message>
        <source>not computed</source>
        <translation>not computed</translation>
    </message>
    <message>
        <source>live link %1</source>
        <translation>live link %1</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Link</translation>
    </message>
    <message>
        <source>no link counters</source>
        <translation>no link counters</translation>
    </message>
    <message>
        <source>End</source>
        <translation>End</translation>
    </message>
    <message>
        <source>unknown (real data)</source>
        <translation>unknown (real data)</translation>
    </message>
    <message>
        <source>Software</source>
        <translation>Software</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Every state (t = %1 s)&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Every state (t = %1 s)&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>Scenario</translation>
    </message>
    <message>
        <source>Installation error α (truth)</source>
        <translation>Installation error α (truth)</translation>
    </message>
    <message>
        <source>Figure %1</source>
        <translation>Figure %1</translation>
    </message>
    <message>
        <source>Figure %1: %2</source>
        <translation>Figure %1: %2</translation>
    </message>
    <message>
        <source>Star definitions</source>
        <translation>Star definitions</translation>
    </message>
    <message>
        <source>%1 frames; %2 CRC failures, %3 gaps, %4 lost, %5 late, %6 duplicates, %7 clock jumps</source>
        <translation>%1 frames; %2 CRC failures, %3 gaps, %4 lost, %5 late, %6 duplicates, %7 clock jumps</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>PASS</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>FAIL</translation>
    </message>
    <message>
        <source>INCONCLUSIVE</source>
        <translation>INCONCLUSIVE</translation>
    </message>
    <message>
        <source>Verdict: %1</source>
        <translation>Verdict: %1</translation>
    </message>
    <message>
        <source>error</source>
        <translation>error</translation>
    </message>
    <message>
        <source>Segment %1: </source>
        <translation>Segment %1: </translation>
    </message>
    <message>
        <source>Star attitude</source>
        <translation>Star attitude</translation>
    </message>
    <message>
        <source>hold</source>
        <translation>hold</translation>
    </message>
    <message>
        <source>rotate %1 %2°</source>
        <translation>rotate %1 %2°</translation>
    </message>
    <message>
        <source>rotate to attitude</source>
        <translation>rotate to attitude</translation>
    </message>
    <message>
        <source>point at %1</source>
        <translation>point at %1</translation>
    </message>
    <message>
        <source>&lt;p class='small'&gt;Tracker attitudes used %1, rejected %2.&lt;/p&gt;</source>
        <translation>&lt;p class='small'&gt;Tracker attitudes used %1, rejected %2.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>device logs, imported into a recording</source>
        <translation>device logs, imported into a recording</translation>
    </message>
    <message>
        <source>Logs</source>
        <translation>Logs</translation>
    </message>
    <message>
        <source>DEVICE_INFO of source %1 in the recording</source>
        <translation>DEVICE_INFO of source %1 in the recording</translation>
    </message>
    <message>
        <source>DEVICE_INFO of source %1 on the link</source>
        <translation>DEVICE_INFO of source %1 on the link</translation>
    </message>
    <message>
        <source>%1, serial %2, firmware %3 (%4)</source>
        <translation>%1, serial %2, firmware %3 (%4)</translation>
    </message>
    <message>
        <source>0 (not set)</source>
        <translation>0 (not set)</translation>
    </message>
    <message>
        <source>&lt;b&gt;the scenario's %1.serial says %2&lt;/b&gt;</source>
        <translation>&lt;b&gt;the scenario's %1.serial says %2&lt;/b&gt;</translation>
    </message>
    <message>
        <source>%1, serial %2 (scenario %3)</source>
        <translation>%1, serial %2 (scenario %3)</translation>
    </message>
    <message>
        <source>model not stated</source>
        <translation>model not stated</translation>
    </message>
    <message>
        <source>not stated</source>
        <translation>not stated</translation>
    </message>
    <message>
        <source>simulated</source>
        <translation>simulated</translation>
    </message>
    <message>
        <source>not identified (no DEVICE_INFO, no scenario %1)</source>
        <translation>not identified (no DEVICE_INFO, no scenario %1)</translation>
    </message>
    <message>
        <source>simulated:</source>
        <translation>simulated:</translation>
    </message>
    <message>
        <source>not applicable (simulation)</source>
        <translation>not applicable (simulation)</translation>
    </message>
    <message>
        <source>source %1</source>
        <translation>source %1</translation>
    </message>
    <message>
        <source>%1: mean %2 °C (%3 to %4 °C, %5 reports)</source>
        <translation>%1: mean %2 °C (%3 to %4 °C, %5 reports)</translation>
    </message>
    <message>
        <source>not reported by the device (no DEVICE_STATUS temperature)</source>
        <translation>not reported by the device (no DEVICE_STATUS temperature)</translation>
    </message>
    <message>
        <source>&lt;h1&gt;Simulation report&lt;/h1&gt;&lt;p class='sim'&gt;SIMULATION: the data were simulated by StarCal. This is not a calibration certificate; it shows what the plan and the stated uncertainties give.&lt;/p&gt;</source>
        <translation>&lt;h1&gt;Simulation report&lt;/h1&gt;&lt;p class='sim'&gt;SIMULATION: the data were simulated by StarCal. This is not a calibration certificate; it shows what the plan and the stated uncertainties give.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h1&gt;Simulation report&lt;/h1&gt;&lt;p class='sim'&gt;SIMULATION: the device marks its data as simulated (the SIMULATED flag of its frames). This is not a calibration certificate.&lt;/p&gt;</source>
        <translation>&lt;h1&gt;Simulation report&lt;/h1&gt;&lt;p class='sim'&gt;SIMULATION: the device marks its data as simulated (the SIMULATED flag of its frames). This is not a calibration certificate.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h1&gt;Calibration certificate&lt;/h1&gt;</source>
        <translation>&lt;h1&gt;Calibration certificate&lt;/h1&gt;</translation>
    </message>
    <message>
        <source>&lt;p class='small'&gt;StarCal: installation error of a star sensor on a strapdown inertial navigation system (SINS), with the gyro drifts and accelerometer biases of its IMU&lt;/p&gt;</source>
        <translation>&lt;p class='small'&gt;StarCal: installation error of a star sensor on a strapdown inertial navigation system (SINS), with the gyro drifts and accelerometer biases of its IMU&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Report No.</source>
        <translation>Report No.</translation>
    </message>
    <message>
        <source>Certificate No.</source>
        <translation>Certificate No.</translation>
    </message>
    <message>
        <source>Date of issue</source>
        <translation>Date of issue</translation>
    </message>
    <message>
        <source>&lt;h2&gt;1 Items calibrated&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;1 Items calibrated&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>Star sensor</source>
        <translation>Star sensor</translation>
    </message>
    <message>
        <source>Turntable</source>
        <translation>Turntable</translation>
    </message>
    <message>
        <source>installation error α of the star sensor (body frame, eq. (1) of the method); gyro drifts ε and accelerometer biases ∇ of the IMU</source>
        <translation>installation error α of the star sensor (body frame, eq. (1) of the method); gyro drifts ε and accelerometer biases ∇ of the IMU</translation>
    </message>
    <message>
        <source>&lt;h2&gt;2 Results&lt;/h2&gt;&lt;p&gt;No run yet.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;2 Results&lt;/h2&gt;&lt;p&gt;No run yet.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h2&gt;2 Results (t = %1 s%2)&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;2 Results (t = %1 s%2)&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>U (k = 2), budget [arcsec]</source>
        <translation>U (k = 2), budget [arcsec]</translation>
    </message>
    <message>
        <source>filter's 2σ [arcsec]</source>
        <translation>filter's 2σ [arcsec]</translation>
    </message>
    <message>
        <source>U (k = 2)</source>
        <translation>U (k = 2)</translation>
    </message>
    <message>
        <source>&lt;td colspan='2'&gt;not calibrated by this run (σ shrank only %1-fold, at least 2-fold expected)&lt;/td&gt;</source>
        <translation>&lt;td colspan='2'&gt;not calibrated by this run (σ shrank only %1-fold, at least 2-fold expected)&lt;/td&gt;</translation>
    </message>
    <message>
        <source>&lt;p class='small'&gt;U is the expanded uncertainty with coverage factor k = 2 (about 95 % for a normal error), from the uncertainty budget of section 5: the filter's σ and every input it takes as exact. Each value is rounded to the last digit of its U.&lt;/p&gt;</source>
        <translation>&lt;p class='small'&gt;U is the expanded uncertainty with coverage factor k = 2 (about 95 % for a normal error), from the uncertainty budget of section 5: the filter's σ and every input it takes as exact. Each value is rounded to the last digit of its U.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p class='small'&gt;U = 2σ of the filter's covariance (k = 2): &lt;b&gt;the uncertainty budget was not computed&lt;/b&gt; (%1), so U leaves out the inputs the filter takes as exact.&lt;/p&gt;</source>
        <translation>&lt;p class='small'&gt;U = 2σ of the filter's covariance (k = 2): &lt;b&gt;the uncertainty budget was not computed&lt;/b&gt; (%1), so U leaves out the inputs the filter takes as exact.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>the session was stopped or the budget skipped</source>
        <translation>the session was stopped or the budget skipped</translation>
    </message>
    <message>
        <source>on the filter's 2σ (no budget)</source>
        <translation>on the filter's 2σ (no budget)</translation>
    </message>
    <message>
        <source>guard band (ILAC-G8:09/2019 4.2.2): accepted when U ≤ %1″ − %2″ = %3″</source>
        <translation>guard band (ILAC-G8:09/2019 4.2.2): accepted when U ≤ %1″ − %2″ = %3″</translation>
    </message>
    <message>
        <source>simple acceptance (ILAC-G8:09/2019 4.2.1, shared risk): accepted when U ≤ %1″</source>
        <translation>simple acceptance (ILAC-G8:09/2019 4.2.1, shared risk): accepted when U ≤ %1″</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Decision rule: %2 (scenario verdict.decision_rule).&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Decision rule: %2 (scenario verdict.decision_rule).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h2&gt;3 Conditions&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;3 Conditions&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>longitude %1°, latitude %2°, height %3 m (WGS-84)</source>
        <translation>longitude %1°, latitude %2°, height %3 m (WGS-84)</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Time</translation>
    </message>
    <message>
        <source>data from %1 (scenario epoch_utc), %2 s of data</source>
        <translation>data from %1 (scenario epoch_utc), %2 s of data</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>Temperature</translation>
    </message>
    <message>
        <source>Atmosphere (model)</source>
        <translation>Atmosphere (model)</translation>
    </message>
    <message>
        <source>%1 hPa, %2 °C, relative humidity %3, %4 µm (refraction)</source>
        <translation>%1 hPa, %2 °C, relative humidity %3, %4 µm (refraction)</translation>
    </message>
    <message>
        <source>no refraction modelled (sky.pressure_hpa 0)</source>
        <translation>no refraction modelled (sky.pressure_hpa 0)</translation>
    </message>
    <message>
        <source>&lt;h2&gt;4 Method&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;4 Method&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;Kalman-filter calibration on a static base after Xu Zhihao et al., "SINS/CNS fast calibration method based on global observability analysis", Infrared and Laser Engineering, 2022: the SINS attitude and velocity errors, the gyro drifts, the accelerometer biases and the installation error α (15 states) are estimated from the star vectors of the star sensor and zero-velocity references while the table holds and turns through the plan (%1 segments, %2 s; the plan is in appendix A). StarCal's departures from the paper (docs/algorithm.md): the sign of M1 follows eq. (1) (the printed one converges to −α); the star innovation has two components in the plane normal to the star and the update is relinearised and iterated; the star references are the observed places of the catalogue (ERFA, IAU 2006/2000A) instead of the paper's eq. (6); %3; %4.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Kalman-filter calibration on a static base after Xu Zhihao et al., "SINS/CNS fast calibration method based on global observability analysis", Infrared and Laser Engineering, 2022: the SINS attitude and velocity errors, the gyro drifts, the accelerometer biases and the installation error α (15 states) are estimated from the star vectors of the star sensor and zero-velocity references while the table holds and turns through the plan (%1 segments, %2 s; the plan is in appendix A). StarCal's departures from the paper (docs/algorithm.md): the sign of M1 follows eq. (1) (the printed one converges to −α); the star innovation has two components in the plane normal to the star and the update is relinearised and iterated; the star references are the observed places of the catalogue (ERFA, IAU 2006/2000A) instead of the paper's eq. (6); %3; %4.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>the initial attitude is the paper's φ0</source>
        <translation>the initial attitude is the paper's φ0</translation>
    </message>
    <message>
        <source>the initial attitude comes from a coarse alignment of the data</source>
        <translation>the initial attitude comes from a coarse alignment of the data</translation>
    </message>
    <message>
        <source>a 16th state estimates the time offset between the star sensor and the IMU</source>
        <translation>a 16th state estimates the time offset between the star sensor and the IMU</translation>
    </message>
    <message>
        <source>the time offset between the star sensor and the IMU is not estimated (it is a term of the budget)</source>
        <translation>the time offset between the star sensor and the IMU is not estimated (it is a term of the budget)</translation>
    </message>
    <message>
        <source>&lt;h2&gt;5 Uncertainty budget (standard uncertainties, arcsec)&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;5 Uncertainty budget (standard uncertainties, arcsec)&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Not computed&lt;/b&gt;: %1.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Not computed&lt;/b&gt;: %1.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>the session was stopped, or the budget was not asked for</source>
        <translation>the session was stopped, or the budget was not asked for</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>Term</translation>
    </message>
    <message>
        <source>u</source>
        <translation>u</translation>
    </message>
    <message>
        <source>Source of u, notes</source>
        <translation>Source of u, notes</translation>
    </message>
    <message>
        <source>filter (its σ)</source>
        <translation>filter (its σ)</translation>
    </message>
    <message>
        <source>the run's covariance, scaled by √NEES where the Monte Carlo check found it too small</source>
        <translation>the run's covariance, scaled by √NEES where the Monte Carlo check found it too small</translation>
    </message>
    <message>
        <source>the run's covariance</source>
        <translation>the run's covariance</translation>
    </message>
    <message>
        <source> (nonlinear)</source>
        <translation> (nonlinear)</translation>
    </message>
    <message>
        <source>&lt;b&gt;combined u&lt;sub&gt;c&lt;/sub&gt;&lt;/b&gt;</source>
        <translation>&lt;b&gt;combined u&lt;sub&gt;c&lt;/sub&gt;&lt;/b&gt;</translation>
    </message>
    <message>
        <source>root sum of squares</source>
        <translation>root sum of squares</translation>
    </message>
    <message>
        <source>&lt;b&gt;U (k = 2)&lt;/b&gt;</source>
        <translation>&lt;b&gt;U (k = 2)&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;p class='small'&gt;Sensitivities: each input off by −u and +u on the receiver side of a noise-free twin of this run (its plan, site, epoch, star sensor, tuning and alignment; stars: %1), the filter run again to t = %2 s; a term's contribution is half the difference of the two final estimates (a central difference). Random inputs (catalogue positions, the rounding of star times) by random draws. Uncorrelated terms, combined as the root sum of squares (GUM).&lt;/p&gt;</source>
        <translation>&lt;p class='small'&gt;Sensitivities: each input off by −u and +u on the receiver side of a noise-free twin of this run (its plan, site, epoch, star sensor, tuning and alignment; stars: %1), the filter run again to t = %2 s; a term's contribution is half the difference of the two final estimates (a central difference). Random inputs (catalogue positions, the rounding of star times) by random draws. Uncorrelated terms, combined as the root sum of squares (GUM).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;Check of the filter's σ for this plan: %1 Monte Carlo runs, NEES %2 %3, %4 %5, %6 %7 (1 when σ is right; band [%8, %9] for the nine calibrated states together): &lt;b&gt;%10&lt;/b&gt;.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Check of the filter's σ for this plan: %1 Monte Carlo runs, NEES %2 %3, %4 %5, %6 %7 (1 when σ is right; band [%8, %9] for the nine calibrated states together): &lt;b&gt;%10&lt;/b&gt;.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>consistent</source>
        <translation>consistent</translation>
    </message>
    <message>
        <source>σ too small for some states (scaled above)</source>
        <translation>σ too small for some states (scaled above)</translation>
    </message>
    <message>
        <source>&lt;h2&gt;6 Traceability&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;6 Traceability&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>catalogue: %1 (%2 stars; file %3)</source>
        <translation>catalogue: %1 (%2 stars; file %3)</translation>
    </message>
    <message>
        <source>synthetic stars of the simulation (exact directions)</source>
        <translation>synthetic stars of the simulation (exact directions)</translation>
    </message>
    <message>
        <source>Star references</source>
        <translation>Star references</translation>
    </message>
    <message>
        <source>; tracker vectors %1 (device.star_vectors)</source>
        <translation>; tracker vectors %1 (device.star_vectors)</translation>
    </message>
    <message>
        <source>Astrometry</source>
        <translation>Astrometry</translation>
    </message>
    <message>
        <source>ERFA %1 (IAU SOFA algorithms)</source>
        <translation>ERFA %1 (IAU SOFA algorithms)</translation>
    </message>
    <message>
        <source>Earth orientation</source>
        <translation>Earth orientation</translation>
    </message>
    <message>
        <source>IERS file %1</source>
        <translation>IERS file %1</translation>
    </message>
    <message>
        <source>UT1 − UTC %1 s, polar motion %2″, %3″ (stated, no IERS file)</source>
        <translation>UT1 − UTC %1 s, polar motion %2″, %3″ (stated, no IERS file)</translation>
    </message>
    <message>
        <source>simulation time (exact)</source>
        <translation>simulation time (exact)</translation>
    </message>
    <message>
        <source>no TIME_SYNC: star and IMU times taken as one clock</source>
        <translation>no TIME_SYNC: star and IMU times taken as one clock</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unknown</translation>
    </message>
    <message>
        <source>source %1: %2, not fitted</source>
        <translation>source %1: %2, not fitted</translation>
    </message>
    <message>
        <source>source %1: %2, fit of %3 pairs, rms residual %4 µs%5</source>
        <translation>source %1: %2, fit of %3 pairs, rms residual %4 µs%5</translation>
    </message>
    <message>
        <source>, stated accuracy %1 µs</source>
        <translation>, stated accuracy %1 µs</translation>
    </message>
    <message>
        <source>TIME_SYNC to TAI (%1): %2</source>
        <translation>TIME_SYNC to TAI (%1): %2</translation>
    </message>
    <message>
        <source>Time source</source>
        <translation>Time source</translation>
    </message>
    <message>
        <source>&lt;h2&gt;7 Data&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;7 Data&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>simulation, seed %1 (settings in appendix C)</source>
        <translation>simulation, seed %1 (settings in appendix C)</translation>
    </message>
    <message>
        <source>sent by the device (errors in appendix B)</source>
        <translation>sent by the device (errors in appendix B)</translation>
    </message>
    <message>
        <source>StarCal %1, Qt %2, ERFA %3</source>
        <translation>StarCal %1, Qt %2, ERFA %3</translation>
    </message>
    <message>
        <source>&lt;h2&gt;8 Signatures&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;8 Signatures&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>Performed by: %1</source>
        <translation>Performed by: %1</translation>
    </message>
    <message>
        <source>Approved by:</source>
        <translation>Approved by:</translation>
    </message>
    <message>
        <source>signature and date</source>
        <translation>signature and date</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Appendix A: plan checks and plan&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Appendix A: plan checks and plan&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;No observability analysis: %1.&lt;/p&gt;</source>
        <translation>&lt;p&gt;No observability analysis: %1.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>none was computed</source>
        <translation>none was computed</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Appendix B: navigation errors φ and δV&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Appendix B: navigation errors φ and δV&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Appendix C: simulation settings&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Appendix C: simulation settings&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>Simulation report No. %1</source>
        <translation>Simulation report No. %1</translation>
    </message>
    <message>
        <source>Calibration certificate No. %1</source>
        <translation>Calibration certificate No. %1</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Page %1 of %2</translation>
    </message>
    <message>
        <source>SIMULATION</source>
        <translation>SIMULATION</translation>
    </message>
    <message>
        <source>StarCal simulation report %1</source>
        <translation>StarCal simulation report %1</translation>
    </message>
    <message>
        <source>StarCal calibration certificate %1</source>
        <translation>StarCal calibration certificate %1</translation>
    </message>
    <message>
        <source>, guard band %1″: U ≤ %2″</source>
        <translation>, guard band %1″: U ≤ %2″</translation>
    </message>
    <message>
        <source>Tolerance U ≤ %1″ (k = 2%2): met</source>
        <translation>Tolerance U ≤ %1″ (k = 2%2): met</translation>
    </message>
    <message>
        <source>Tolerance U ≤ %1″ (k = 2%2): not met (%3)</source>
        <translation>Tolerance U ≤ %1″ (k = 2%2): not met (%3)</translation>
    </message>
    <message>
        <source>Not calibrated by this run: %1: σ shrank less than %2-fold (%3)</source>
        <translation>Not calibrated by this run: %1: σ shrank less than %2-fold (%3)</translation>
    </message>
    <message>
        <source>Next step: %1</source>
        <translation>Next step: %1</translation>
    </message>
    <message>
        <source>state</source>
        <translation>state</translation>
    </message>
    <message>
        <source>no turn beats holding now (worst %1 σ/σ0 %2): extend the holds or the plan</source>
        <translation>no turn beats holding now (worst %1 σ/σ0 %2): extend the holds or the plan</translation>
    </message>
    <message>
        <source>turn about %1 by %2° at %3°/s, then hold %4 s: worst %5 σ/σ0 %6 → %7</source>
        <translation>turn about %1 by %2° at %3°/s, then hold %4 s: worst %5 σ/σ0 %6 → %7</translation>
    </message>
</context>
<context>
    <name>SessionController</name>
    <message>
        <source>choose a recording (.scr) to replay</source>
        <translation>choose a recording (.scr) to replay</translation>
    </message>
    <message>
        <source>the recording %1 does not exist</source>
        <translation>the recording %1 does not exist</translation>
    </message>
    <message>
        <source>the recording %1 cannot be read</source>
        <translation>the recording %1 cannot be read</translation>
    </message>
    <message>
        <source>a TCP client needs the device's port (1..65535); port 0 only makes sense for a listener</source>
        <translation>a TCP client needs the device's port (1..65535); port 0 only makes sense for a listener</translation>
    </message>
    <message>
        <source>the idle timeout must be 0 (never) or a positive number of seconds</source>
        <translation>the idle timeout must be 0 (never) or a positive number of seconds</translation>
    </message>
    <message>
        <source>the recording file %1 exists already (a recording never overwrites a file)</source>
        <translation>the recording file %1 exists already (a recording never overwrites a file)</translation>
    </message>
</context>
<context>
    <name>Verdict</name>
    <message>
        <source>No star used</source>
        <translation>No star used</translation>
    </message>
    <message>
        <source>Too few stars used</source>
        <translation>Too few stars used</translation>
    </message>
    <message>
        <source>Stars rejected</source>
        <translation>Stars rejected</translation>
    </message>
    <message>
        <source>Innovations too large (NIS)</source>
        <translation>Innovations too large (NIS)</translation>
    </message>
    <message>
        <source>Innovations too small (NIS): sigmas pessimistic</source>
        <translation>Innovations too small (NIS): sigmas pessimistic</translation>
    </message>
    <message>
        <source>Innovations consistent (NIS)</source>
        <translation>Innovations consistent (NIS)</translation>
    </message>
    <message>
        <source>NIS not tested</source>
        <translation>NIS not tested</translation>
    </message>
    <message>
        <source>Long run of rejected stars</source>
        <translation>Long run of rejected stars</translation>
    </message>
    <message>
        <source>Sigma target not reached</source>
        <translation>Sigma target not reached</translation>
    </message>
    <message>
        <source>Sigma targets reached</source>
        <translation>Sigma targets reached</translation>
    </message>
    <message>
        <source>Installation error not determined</source>
        <translation>Installation error not determined</translation>
    </message>
    <message>
        <source>Weakly observable states</source>
        <translation>Weakly observable states</translation>
    </message>
    <message>
        <source>Every calibrated state observable</source>
        <translation>Every calibrated state observable</translation>
    </message>
    <message>
        <source>Observability not checked</source>
        <translation>Observability not checked</translation>
    </message>
    <message>
        <source>Clock fit residual high</source>
        <translation>Clock fit residual high</translation>
    </message>
    <message>
        <source>Run stopped</source>
        <translation>Run stopped</translation>
    </message>
    <message>
        <source>Plan incomplete</source>
        <translation>Plan incomplete</translation>
    </message>
    <message>
        <source>Tolerance not met</source>
        <translation>Tolerance not met</translation>
    </message>
    <message>
        <source>Tolerance met</source>
        <translation>Tolerance met</translation>
    </message>
    <message>
        <source>: </source>
        <translation>: </translation>
    </message>
    <message>
        <source>the run was stopped before its end</source>
        <translation>the run was stopped before its end</translation>
    </message>
    <message>
        <source>the run was stopped before its end (%1)</source>
        <translation>the run was stopped before its end (%1)</translation>
    </message>
    <message>
        <source>the data end at %1 s, the plan at %2 s</source>
        <translation>the data end at %1 s, the plan at %2 s</translation>
    </message>
    <message>
        <source>no star update was made: nothing calibrated alpha</source>
        <translation>no star update was made: nothing calibrated alpha</translation>
    </message>
    <message>
        <source>all %1 star updates were rejected by the innovation gate</source>
        <translation>all %1 star updates were rejected by the innovation gate</translation>
    </message>
    <message>
        <source>%1 % of the star updates rejected (%2 of %3): fewer than %4 % used</source>
        <translation>%1 % of the star updates rejected (%2 of %3): fewer than %4 % used</translation>
    </message>
    <message>
        <source>%1 % of the star updates rejected (%2 of %3)</source>
        <translation>%1 % of the star updates rejected (%2 of %3)</translation>
    </message>
    <message>
        <source>%1 accepted star updates after the first %2 star frames: too few for a NIS test (at least %3)</source>
        <translation>%1 accepted star updates after the first %2 star frames: too few for a NIS test (at least %3)</translation>
    </message>
    <message>
        <source>NIS mean %1 per degree of freedom over %2 accepted star updates, %3 % interval [%4, %5]</source>
        <translation>NIS mean %1 per degree of freedom over %2 accepted star updates, %3 % interval [%4, %5]</translation>
    </message>
    <message>
        <source> (chi-square truncated at the gate %1)</source>
        <translation> (chi-square truncated at the gate %1)</translation>
    </message>
    <message>
        <source>; the %1 updates of the first %2 star frames left out (filter start-up)</source>
        <translation>; the %1 updates of the first %2 star frames left out (filter start-up)</translation>
    </message>
    <message>
        <source>: the innovations are larger than the filter expects (R or Q too small, or a model error)</source>
        <translation>: the innovations are larger than the filter expects (R or Q too small, or a model error)</translation>
    </message>
    <message>
        <source>: the innovations are smaller than the filter expects (R too large or covariance inflated: the sigmas are pessimistic)</source>
        <translation>: the innovations are smaller than the filter expects (R too large or covariance inflated: the sigmas are pessimistic)</translation>
    </message>
    <message>
        <source>%1 consecutive star updates rejected over %2 star frames from t = %3 s (limit %4 frames)</source>
        <translation>%1 consecutive star updates rejected over %2 star frames from t = %3 s (limit %4 frames)</translation>
    </message>
    <message>
        <source>final sigma above the target: %1</source>
        <translation>final sigma above the target: %1</translation>
    </message>
    <message>
        <source>every requested sigma target was reached</source>
        <translation>every requested sigma target was reached</translation>
    </message>
    <message>
        <source>no initial sigma: the shrinking of the sigmas was not checked</source>
        <translation>no initial sigma: the shrinking of the sigmas was not checked</translation>
    </message>
    <message>
        <source>sigma shrank less than %1-fold from its initial value: %2</source>
        <translation>sigma shrank less than %1-fold from its initial value: %2</translation>
    </message>
    <message>
        <source>every alpha sigma shrank at least %1-fold, every eps and nabla sigma at least %2-fold</source>
        <translation>every alpha sigma shrank at least %1-fold, every eps and nabla sigma at least %2-fold</translation>
    </message>
    <message>
        <source>alpha has not converged to the tolerance U &lt;= %1" (k = 2): %2</source>
        <translation>alpha has not converged to the tolerance U &lt;= %1" (k = 2): %2</translation>
    </message>
    <message>
        <source>every alpha axis converged to U &lt;= %1" (k = 2)</source>
        <translation>every alpha axis converged to U &lt;= %1" (k = 2)</translation>
    </message>
    <message>
        <source>clock fit of %1: rms residual %2 us above %3 us: star times are not trustworthy</source>
        <translation>clock fit of %1: rms residual %2 us above %3 us: star times are not trustworthy</translation>
    </message>
    <message>
        <source>clock fit of %1: rms residual %2 us above %3 us</source>
        <translation>clock fit of %1: rms residual %2 us above %3 us</translation>
    </message>
    <message>
        <source>IMU clock rate not applied to every sample</source>
        <translation>IMU clock rate not applied to every sample</translation>
    </message>
    <message>
        <source>%1 % of the IMU samples kept their interval on the IMU clock, which runs %2 ppm against TAI: the accelerometer bias may be off by up to %3 ug, more than %4 sigma (%5 ug)</source>
        <translation>%1 % of the IMU samples kept their interval on the IMU clock, which runs %2 ppm against TAI: the accelerometer bias may be off by up to %3 ug, more than %4 sigma (%5 ug)</translation>
    </message>
    <message>
        <source>IMU clock rate unknown</source>
        <translation>IMU clock rate unknown</translation>
    </message>
    <message>
        <source>IMU clock rate as stated</source>
        <translation>IMU clock rate as stated</translation>
    </message>
    <message>
        <source>the IMU clock is not related to TAI (no TIME_SYNC) and its rate was not stated: nabla includes the clock's rate error, %1 ug per ppm (a %2 ppm crystal: %3 ug; nabla sigma %4 ug). A PPS/TIME_SYNC link or the stated rate (--imu-clock-ppm) removes it</source>
        <translation>the IMU clock is not related to TAI (no TIME_SYNC) and its rate was not stated: nabla includes the clock's rate error, %1 ug per ppm (a %2 ppm crystal: %3 ug; nabla sigma %4 ug). A PPS/TIME_SYNC link or the stated rate (--imu-clock-ppm) removes it</translation>
    </message>
    <message>
        <source>the IMU sample intervals were corrected by the stated clock rate of %1 ppm (no TIME_SYNC: not measured)</source>
        <translation>the IMU sample intervals were corrected by the stated clock rate of %1 ppm (no TIME_SYNC: not measured)</translation>
    </message>
    <message>
        <source>Velocity residuals too large (zero-velocity NIS)</source>
        <translation>Velocity residuals too large (zero-velocity NIS)</translation>
    </message>
    <message>
        <source>Velocity residuals small (zero-velocity NIS)</source>
        <translation>Velocity residuals small (zero-velocity NIS)</translation>
    </message>
    <message>
        <source>Velocity residuals consistent (zero-velocity NIS)</source>
        <translation>Velocity residuals consistent (zero-velocity NIS)</translation>
    </message>
    <message>
        <source>Zero-velocity NIS not tested</source>
        <translation>Zero-velocity NIS not tested</translation>
    </message>
    <message>
        <source>IMU samples flagged faulty</source>
        <translation>IMU samples flagged faulty</translation>
    </message>
    <message>
        <source>%1 zero-velocity updates: too few for a NIS test (at least %2)</source>
        <translation>%1 zero-velocity updates: too few for a NIS test (at least %2)</translation>
    </message>
    <message>
        <source>zero-velocity NIS mean %1 per degree of freedom over %2 updates, %3 % interval [%4, %5]</source>
        <translation>zero-velocity NIS mean %1 per degree of freedom over %2 updates, %3 % interval [%4, %5]</translation>
    </message>
    <message>
        <source>: the velocity residuals are larger than the filter expects (an accelerometer scale or axis error, a moving base, or zero_velocity.sigma_m_s too small)</source>
        <translation>: the velocity residuals are larger than the filter expects (an accelerometer scale or axis error, a moving base, or zero_velocity.sigma_m_s too small)</translation>
    </message>
    <message>
        <source>: smaller than zero_velocity.sigma_m_s implies (an upper bound: the reference is exact on a static base)</source>
        <translation>: smaller than zero_velocity.sigma_m_s implies (an upper bound: the reference is exact on a static base)</translation>
    </message>
    <message>
        <source>%1 of %2 IMU samples (%3 %) flagged GYRO_FAULT, ACCEL_FAULT or saturated by the sensor were used</source>
        <translation>%1 of %2 IMU samples (%3 %) flagged GYRO_FAULT, ACCEL_FAULT or saturated by the sensor were used</translation>
    </message>
    <message>
        <source>: more than %1 %, the estimate cannot be trusted</source>
        <translation>: more than %1 %, the estimate cannot be trusted</translation>
    </message>
    <message>
        <source>zero-velocity NIS mean %1 per degree of freedom over the %2 updates from t = %3 s to %4 s, above %5 (the %6 % bound over %7 windows of %2 updates)</source>
        <translation>zero-velocity NIS mean %1 per degree of freedom over the %2 updates from t = %3 s to %4 s, above %5 (the %6 % bound over %7 windows of %2 updates)</translation>
    </message>
    <message>
        <source>IMU tilt far from the stated attitude</source>
        <translation>IMU tilt far from the stated attitude</translation>
    </message>
    <message>
        <source>Installation far outside its prior</source>
        <translation>Installation far outside its prior</translation>
    </message>
    <message>
        <source>Star-IMU time offset beyond its prior</source>
        <translation>Star-IMU time offset beyond its prior</translation>
    </message>
    <message>
        <source>Star-IMU time offset not determined</source>
        <translation>Star-IMU time offset not determined</translation>
    </message>
    <message>
        <source>Uncertainty budget not computed</source>
        <translation>Uncertainty budget not computed</translation>
    </message>
    <message>
        <source>Filter sigma too small (Monte Carlo check)</source>
        <translation>Filter sigma too small (Monte Carlo check)</translation>
    </message>
    <message>
        <source>sigma shrank only %1-fold from its initial value (at least %2-fold expected; the plan or the star data did not make these states observable)</source>
        <translation>sigma shrank only %1-fold from its initial value (at least %2-fold expected; the plan or the star data did not make these states observable)</translation>
    </message>
    <message>
        <source>alpha has not converged to the tolerance U &lt;= %1" (k = 2, uncertainty budget, guard band %3": U &lt;= %4"): %2</source>
        <translation>alpha has not converged to the tolerance U &lt;= %1" (k = 2, uncertainty budget, guard band %3": U &lt;= %4"): %2</translation>
    </message>
    <message>
        <source>alpha has not converged to the tolerance U &lt;= %1" (k = 2, uncertainty budget, simple acceptance): %2</source>
        <translation>alpha has not converged to the tolerance U &lt;= %1" (k = 2, uncertainty budget, simple acceptance): %2</translation>
    </message>
    <message>
        <source>every alpha axis converged to U &lt;= %1" (k = 2, uncertainty budget, guard band %2": U &lt;= %3")</source>
        <translation>every alpha axis converged to U &lt;= %1" (k = 2, uncertainty budget, guard band %2": U &lt;= %3")</translation>
    </message>
    <message>
        <source>every alpha axis converged to U &lt;= %1" (k = 2, uncertainty budget, simple acceptance)</source>
        <translation>every alpha axis converged to U &lt;= %1" (k = 2, uncertainty budget, simple acceptance)</translation>
    </message>
    <message>
        <source>the uncertainty budget could not be computed (%1): U is the filter's 2 sigma alone, without the inputs it takes as exact</source>
        <translation>the uncertainty budget could not be computed (%1): U is the filter's 2 sigma alone, without the inputs it takes as exact</translation>
    </message>
    <message>
        <source>the Monte Carlo check of this plan (%1 runs) found the filter's sigma too small: NEES %2 above %3 (the band of the nine states); the budget scales those sigmas by sqrt(NEES)</source>
        <translation>the Monte Carlo check of this plan (%1 runs) found the filter's sigma too small: NEES %2 above %3 (the band of the nine states); the budget scales those sigmas by sqrt(NEES)</translation>
    </message>
    <message>
        <source>the alignment found the IMU %1 deg from the vertical the scenario states (pitch %2, roll %3 deg stated; pitch %4, roll %5 deg found; limit %6 deg): the axis maps (--imu-axes, --star-axes) are the likely cause, or the scenario's initial attitude</source>
        <translation>the alignment found the IMU %1 deg from the vertical the scenario states (pitch %2, roll %3 deg stated; pitch %4, roll %5 deg found; limit %6 deg): the axis maps (--imu-axes, --star-axes) are the likely cause, or the scenario's initial attitude</translation>
    </message>
    <message>
        <source>the installation estimate is far outside its stated prior (more than %1 sigma): %2: the axis maps (--imu-axes, --star-axes) are the likely cause, or the stated installation prior is too small</source>
        <translation>the installation estimate is far outside its stated prior (more than %1 sigma): %2: the axis maps (--imu-axes, --star-axes) are the likely cause, or the stated installation prior is too small</translation>
    </message>
    <message>
        <source>the star frames of the turn at t = %1-%2 s say the star times are %3 ms off the IMU's, but the time-offset state had settled at %4 +- %5 ms: the offset changed (a star clock drifting against the IMU's?), the star times are not trustworthy; relate the clocks (TIME_SYNC)</source>
        <translation>the star frames of the turn at t = %1-%2 s say the star times are %3 ms off the IMU's, but the time-offset state had settled at %4 +- %5 ms: the offset changed (a star clock drifting against the IMU's?), the star times are not trustworthy; relate the clocks (TIME_SYNC)</translation>
    </message>
    <message>
        <source>the star frames of the turn at t = %1-%2 s fit best with star times %3 ms off the IMU's, the end of the range searched (+-%4 ms): the star-IMU time offset lies beyond it and was not found; relate the clocks (TIME_SYNC, or the star log's --star-offset-ms)</source>
        <translation>the star frames of the turn at t = %1-%2 s fit best with star times %3 ms off the IMU's, the end of the range searched (+-%4 ms): the star-IMU time offset lies beyond it and was not found; relate the clocks (TIME_SYNC, or the star log's --star-offset-ms)</translation>
    </message>
    <message>
        <source>the star times are %1 ms off the IMU's (search after the turn at t = %2-%3 s), beyond the time-offset state's prior of %4 ms; the state restarted there and ended at %5 +- %6 ms (the stars of that turn were lost: relate the clocks, TIME_SYNC or the star log's --star-offset-ms)</source>
        <translation>the star times are %1 ms off the IMU's (search after the turn at t = %2-%3 s), beyond the time-offset state's prior of %4 ms; the state restarted there and ended at %5 +- %6 ms (the stars of that turn were lost: relate the clocks, TIME_SYNC or the star log's --star-offset-ms)</translation>
    </message>
    <message>
        <source>the star times are %1 ms off the IMU's (search after the turn at t = %2-%3 s), beyond the time-offset state's prior of %4 ms; the state restarted there but ended at %5 +- %6 ms, which disagrees: the star times are not trustworthy</source>
        <translation>the star times are %1 ms off the IMU's (search after the turn at t = %2-%3 s), beyond the time-offset state's prior of %4 ms; the state restarted there but ended at %5 +- %6 ms, which disagrees: the star times are not trustworthy</translation>
    </message>
    <message>
        <source>the star-IMU time offset was not determined (%1 +- %2 ms against a prior of %3 ms): no star was seen while the body turned, so an offset beyond the prior would go unseen</source>
        <translation>the star-IMU time offset was not determined (%1 +- %2 ms against a prior of %3 ms): no star was seen while the body turned, so an offset beyond the prior would go unseen</translation>
    </message>
    <message>
        <source>Noise understated: sigmas too small</source>
        <translation>Noise understated: sigmas too small</translation>
    </message>
    <message>
        <source>Noise overstated: sigmas pessimistic</source>
        <translation>Noise overstated: sigmas pessimistic</translation>
    </message>
    <message>
        <source>Noise as stated</source>
        <translation>Noise as stated</translation>
    </message>
    <message>
        <source>Noise not checked</source>
        <translation>Noise not checked</translation>
    </message>
    <message>
        <source>star noise</source>
        <translation>star noise</translation>
    </message>
    <message>
        <source> (x, y, z)</source>
        <translation> (x, y, z)</translation>
    </message>
    <message>
        <source>the gyro increments (1-s blocks)</source>
        <translation>the gyro increments (1-s blocks)</translation>
    </message>
    <message>
        <source>the velocity innovations (between zero-velocity updates)</source>
        <translation>the velocity innovations (between zero-velocity updates)</translation>
    </message>
    <message>
        <source>the star residuals (about each static stretch's best-fitting attitude)</source>
        <translation>the star residuals (about each static stretch's best-fitting attitude)</translation>
    </message>
    <message>
        <source>%1 (%2): the scenario states %3 %7, the data show %4 %7%5, %6x more, from %8 of %9 s of static segments: the filter's sigmas are too small; set %2 to the data's value</source>
        <translation>%1 (%2): the scenario states %3 %7, the data show %4 %7%5, %6x more, from %8 of %9 s of static segments: the filter's sigmas are too small; set %2 to the data's value</translation>
    </message>
    <message>
        <source>%1 (%2): the scenario states %3 %7, the data show %4 %7%5, %6x less, from %8 of %9 s of static segments: the filter's sigmas are pessimistic; set %2 to the data's value</source>
        <translation>%1 (%2): the scenario states %3 %7, the data show %4 %7%5, %6x less, from %8 of %9 s of static segments: the filter's sigmas are pessimistic; set %2 to the data's value</translation>
    </message>
    <message>
        <source>the scenario's noise is within %1x of what the static data show: %2 (stated / data)</source>
        <translation>the scenario's noise is within %1x of what the static data show: %2 (stated / data)</translation>
    </message>
    <message>
        <source>too little static data to check %1 (%2 s of static IMU data)</source>
        <translation>too little static data to check %1 (%2 s of static IMU data)</translation>
    </message>
</context>
<context>
    <name>starcal::SkyView</name>
    <message>
        <source> (below horizon)</source>
        <translation> (below horizon)</translation>
    </message>
    <message>
        <source>Sun</source>
        <translation>Sun</translation>
    </message>
    <message>
        <source>Moon</source>
        <translation>Moon</translation>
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
        <translation>Allan deviation [%1]</translation>
    </message>
</context>
<context>
    <name>starcal::gui::DesignDialog</name>
    <message>
        <source>Design plan</source>
        <translation>Design plan</translation>
    </message>
    <message>
        <source>1-sigma to reach, display units: alpha=1,1,3[,eps=...,nabla=...] or alpha_z=3</source>
        <translation>1-sigma to reach, display units: alpha=1,1,3[,eps=...,nabla=...] or alpha_z=3</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Target</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>Table</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>Axes</translation>
    </message>
    <message>
        <source> deg/s</source>
        <translation> deg/s</translation>
    </message>
    <message>
        <source> deg/s²</source>
        <translation> deg/s²</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Max rate</source>
        <translation>Max rate</translation>
    </message>
    <message>
        <source>Max acceleration</source>
        <translation>Max acceleration</translation>
    </message>
    <message>
        <source>Settle</source>
        <translation>Settle</translation>
    </message>
    <message>
        <source>Max duration</source>
        <translation>Max duration</translation>
    </message>
    <message>
        <source>&amp;Design</source>
        <translation>&amp;Design</translation>
    </message>
    <message>
        <source>&amp;Cancel search</source>
        <translation>&amp;Cancel search</translation>
    </message>
    <message>
        <source>&amp;Load into plan editor</source>
        <translation>&amp;Load into plan editor</translation>
    </message>
    <message>
        <source>Design failed: %1</source>
        <translation>Design failed: %1</translation>
    </message>
    <message>
        <source>Search cancelled.
</source>
        <translation>Search cancelled.
</translation>
    </message>
    <message>
        <source>Reached: a %1 s plan (the paper plan takes %2 s), %3 predictions in %4 s.
</source>
        <translation>Reached: a %1 s plan (the paper plan takes %2 s), %3 predictions in %4 s.
</translation>
    </message>
    <message>
        <source>Not reached within the limits:
%1
Best plan found: %2 s.
</source>
        <translation>Not reached within the limits:
%1
Best plan found: %2 s.
</translation>
    </message>
    <message>
        <source>
state      target    designed  paper plan
</source>
        <translation>
state      target    designed  paper plan
</translation>
    </message>
    <message>
        <source>Reached</source>
        <translation>Reached</translation>
    </message>
    <message>
        <source>Not reached</source>
        <translation>Not reached</translation>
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
        <source>&lt;b&gt;Estimates at t = %1 s&lt;/b&gt;</source>
        <translation>&lt;b&gt;Estimates at t = %1 s&lt;/b&gt;</translation>
    </message>
    <message>
        <source>show φ, δV</source>
        <translation>show φ, δV</translation>
    </message>
    <message>
        <source>The attitude and velocity errors: navigation states, not calibration results</source>
        <translation>The attitude and velocity errors: navigation states, not calibration results</translation>
    </message>
</context>
<context>
    <name>starcal::gui::HealthPanel</name>
    <message>
        <source>Counter</source>
        <translation>Counter</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Value</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Link</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Device</translation>
    </message>
    <message>
        <source>Frames decoded</source>
        <translation>Frames decoded</translation>
    </message>
    <message>
        <source>IMU frames / samples</source>
        <translation>IMU frames / samples</translation>
    </message>
    <message>
        <source>Star frames / used / stale</source>
        <translation>Star frames / used / stale</translation>
    </message>
    <message>
        <source>Stars used / gated</source>
        <translation>Stars used / gated</translation>
    </message>
    <message>
        <source>Truth frames</source>
        <translation>Truth frames</translation>
    </message>
    <message>
        <source>Frames lost (gaps)</source>
        <translation>Frames lost (gaps)</translation>
    </message>
    <message>
        <source>Duplicates dropped</source>
        <translation>Duplicates dropped</translation>
    </message>
    <message>
        <source>Late used / discarded</source>
        <translation>Late used / discarded</translation>
    </message>
    <message>
        <source>CRC failures (hdr / payload)</source>
        <translation>CRC failures (hdr / payload)</translation>
    </message>
    <message>
        <source>Bytes skipped</source>
        <translation>Bytes skipped</translation>
    </message>
    <message>
        <source>Clock steps</source>
        <translation>Clock steps</translation>
    </message>
    <message>
        <source>IMU gaps bridged</source>
        <translation>IMU gaps bridged</translation>
    </message>
    <message>
        <source>Device faults</source>
        <translation>Device faults</translation>
    </message>
    <message>
        <source>Latency p50/p99/max</source>
        <translation>Latency p50/p99/max</translation>
    </message>
    <message>
        <source>Last data</source>
        <translation>Last data</translation>
    </message>
    <message>
        <source>Recorded</source>
        <translation>Recorded</translation>
    </message>
    <message>
        <source>Stream</source>
        <translation>Stream</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Frames</translation>
    </message>
    <message>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <source>Lost</source>
        <translation>Lost</translation>
    </message>
    <message>
        <source>Late</source>
        <translation>Late</translation>
    </message>
    <message>
        <source>Dup.</source>
        <translation>Dup.</translation>
    </message>
    <message>
        <source>Clock</source>
        <translation>Clock</translation>
    </message>
    <message>
        <source>Frames missing now (gaps minus late arrivals)</source>
        <translation>Frames missing now (gaps minus late arrivals)</translation>
    </message>
    <message>
        <source>Clock steps: backwards, jumps, announced discontinuities, time-base changes</source>
        <translation>Clock steps: backwards, jumps, announced discontinuities, time-base changes</translation>
    </message>
    <message>
        <source>&lt;b&gt;Streams&lt;/b&gt;</source>
        <translation>&lt;b&gt;Streams&lt;/b&gt;</translation>
    </message>
    <message>
        <source>No live session yet</source>
        <translation>No live session yet</translation>
    </message>
    <message>
        <source>Replay, t = %1 s</source>
        <translation>Replay, t = %1 s</translation>
    </message>
    <message>
        <source>Live, t = %1 s</source>
        <translation>Live, t = %1 s</translation>
    </message>
    <message>
        <source>(no DEVICE_INFO yet)</source>
        <translation>(no DEVICE_INFO yet)</translation>
    </message>
    <message>
        <source> (simulated, truth %1)</source>
        <translation> (simulated, truth %1)</translation>
    </message>
    <message>
        <source>on</source>
        <translation>on</translation>
    </message>
    <message>
        <source>off</source>
        <translation>off</translation>
    </message>
    <message>
        <source>%1 / %2 / %3 ms</source>
        <translation>%1 / %2 / %3 ms</translation>
    </message>
    <message>
        <source>%1 s ago</source>
        <translation>%1 s ago</translation>
    </message>
    <message>
        <source>%1 records, %2 MB</source>
        <translation>%1 records, %2 MB</translation>
    </message>
    <message numerus="yes">
        <source>%n gap(s)</source>
        <translation><numerusform>%n gap</numerusform><numerusform>%n gaps</numerusform></translation>
    </message>
    <message>
        <source>Frame rate in the device's time over the last second</source>
        <translation>Frame rate in the device's time over the last second</translation>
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
    <message>
        <source>beyond the range</source>
        <translation>beyond the range</translation>
    </message>
</context>
<context>
    <name>starcal::gui::LinkSettingsPanel</name>
    <message>
        <source>UDP (receive datagrams)</source>
        <translation>UDP (receive datagrams)</translation>
    </message>
    <message>
        <source>TCP client (connect to the device)</source>
        <translation>TCP client (connect to the device)</translation>
    </message>
    <message>
        <source>TCP listen (the device connects)</source>
        <translation>TCP listen (the device connects)</translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation>Serial port</translation>
    </message>
    <message>
        <source>UDP and TCP listen: the local address to bind (127.0.0.1 = this computer only; 0.0.0.0 accepts every network). TCP client: the device's address.</source>
        <translation>UDP and TCP listen: the local address to bind (127.0.0.1 = this computer only; 0.0.0.0 accepts every network). TCP client: the device's address.</translation>
    </message>
    <message>
        <source>0..65535; 0 lets a listener pick a free port (shown once it listens)</source>
        <translation>0..65535; 0 lets a listener pick a free port (shown once it listens)</translation>
    </message>
    <message>
        <source>Record to</source>
        <translation>Record to</translation>
    </message>
    <message>
        <source>a new timestamped file under %1</source>
        <translation>a new timestamped file under %1</translation>
    </message>
    <message>
        <source>A new file (an existing one is never overwritten); empty = a timestamped file in the application's recordings folder</source>
        <translation>A new file (an existing one is never overwritten); empty = a timestamped file in the application's recordings folder</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Choose the recording file</source>
        <translation>Choose the recording file</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>never</source>
        <translation>never</translation>
    </message>
    <message>
        <source>The session ends after this long without data (counted from the first data)</source>
        <translation>The session ends after this long without data (counted from the first data)</translation>
    </message>
    <message>
        <source>Host</source>
        <translation>Host</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Device</translation>
    </message>
    <message>
        <source>Baud rate</source>
        <translation>Baud rate</translation>
    </message>
    <message>
        <source>Transport</source>
        <translation>Transport</translation>
    </message>
    <message>
        <source>Idle timeout</source>
        <translation>Idle timeout</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Address</translation>
    </message>
    <message>
        <source>Record the session to</source>
        <translation>Record the session to</translation>
    </message>
    <message>
        <source>StarCal recordings (*.scr)</source>
        <translation>StarCal recordings (*.scr)</translation>
    </message>
    <message>
        <source>give a host address</source>
        <translation>give a host address</translation>
    </message>
</context>
<context>
    <name>starcal::gui::MainWindow</name>
    <message>
        <source>Idle</source>
        <translation>Idle</translation>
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
    <message>
        <source>Sky</source>
        <translation>Sky</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Link</translation>
    </message>
    <message>
        <source>Procedure</source>
        <translation>Procedure</translation>
    </message>
    <message>
        <source>Link health</source>
        <translation>Link health</translation>
    </message>
    <message>
        <source>Replaying %1 (scenario %2)</source>
        <translation>Replaying %1 (scenario %2)</translation>
    </message>
    <message>
        <source>Listening on %1</source>
        <translation>Listening on %1</translation>
    </message>
    <message>
        <source>Session stopped: %1</source>
        <translation>Session stopped: %1</translation>
    </message>
    <message>
        <source>Session ended: %1</source>
        <translation>Session ended: %1</translation>
    </message>
    <message>
        <source>A live device does not wait: pause is not available for a live link (Stop ends the session)</source>
        <translation>A live device does not wait: pause is not available for a live link (Stop ends the session)</translation>
    </message>
    <message>
        <source>A live session runs at the device's pace</source>
        <translation>A live session runs at the device's pace</translation>
    </message>
    <message>
        <source>The language changes when this run has ended and the window is rebuilt, or at the next start.</source>
        <translation>The language changes when this run has ended and the window is rebuilt, or at the next start.</translation>
    </message>
    <message>
        <source>Error ±3σ</source>
        <translation>Error ±3σ</translation>
    </message>
    <message>
        <source>Estimate vs truth</source>
        <translation>Estimate vs truth</translation>
    </message>
    <message>
        <source>Error / σ</source>
        <translation>Error / σ</translation>
    </message>
    <message>
        <source>log |error| with σ</source>
        <translation>log |error| with σ</translation>
    </message>
    <message>
        <source>Converged view</source>
        <translation>Converged view</translation>
    </message>
    <message>
        <source>The last part of the run, from where every σ came within 1.5 times its final value</source>
        <translation>The last part of the run, from where every σ came within 1.5 times its final value</translation>
    </message>
    <message>
        <source>Wheel: time zoom · Ctrl+wheel: value zoom · Shift+drag: box zoom · double click: fit · click a legend entry: hide it</source>
        <translation>Wheel: time zoom · Ctrl+wheel: value zoom · Shift+drag: box zoom · double click: fit · click a legend entry: hide it</translation>
    </message>
    <message>
        <source>View:</source>
        <translation>View:</translation>
    </message>
    <message>
        <source>&amp;Converged view</source>
        <translation>&amp;Converged view</translation>
    </message>
    <message>
        <source>The data have no truth: the estimate is drawn with its ±3σ band</source>
        <translation>The data have no truth: the estimate is drawn with its ±3σ band</translation>
    </message>
    <message>
        <source>Run stopped at t = %1 s: %2</source>
        <translation>Run stopped at t = %1 s: %2</translation>
    </message>
    <message>
        <source>Run finished: %1 s, %2 stars used, %3 rejected: %4</source>
        <translation>Run finished: %1 s, %2 stars used, %3 rejected: %4</translation>
    </message>
    <message>
        <source>&amp;Design plan…</source>
        <translation>&amp;Design plan…</translation>
    </message>
    <message>
        <source>Design plan</source>
        <translation>Design plan</translation>
    </message>
    <message>
        <source>Wheel: zoom t · Ctrl+wheel: zoom y · Shift+drag: box · double click: fit · click legend: hide</source>
        <translation>Wheel: zoom t · Ctrl+wheel: zoom y · Shift+drag: box · double click: fit · click legend: hide</translation>
    </message>
    <message>
        <source>Device log: choose the IMU log and the star log</source>
        <translation>Device log: choose the IMU log and the star log</translation>
    </message>
    <message>
        <source>IMU log %1, star log %2%3 (%4 IMU samples, %5 star frames, %6 attitude records)</source>
        <translation>IMU log %1, star log %2%3 (%4 IMU samples, %5 star frames, %6 attitude records)</translation>
    </message>
    <message>
        <source>, clock pairs %1</source>
        <translation>, clock pairs %1</translation>
    </message>
    <message>
        <source>Device log: %1</source>
        <translation>Device log: %1</translation>
    </message>
    <message>
        <source>Device logs imported: %1</source>
        <translation>Device logs imported: %1</translation>
    </message>
    <message>
        <source>Importing</source>
        <translation>Importing</translation>
    </message>
    <message>
        <source>Importing the device logs %1 and %2…</source>
        <translation>Importing the device logs %1 and %2…</translation>
    </message>
    <message>
        <source>Device logs unchanged since their import: replaying %1 (%2)</source>
        <translation>Device logs unchanged since their import: replaying %1 (%2)</translation>
    </message>
    <message>
        <source>JSON files (*.json);;StarCal recordings (*.scr)</source>
        <translation>JSON files (*.json);;StarCal recordings (*.scr)</translation>
    </message>
    <message>
        <source>%1: the scenario being edited is kept; the replay runs the recording's own scenario (%2)</source>
        <translation>%1: the scenario being edited is kept; the replay runs the recording's own scenario (%2)</translation>
    </message>
    <message numerus="yes">
        <source>Recording %1 opened: its scenario %2 (%n plan segments) is in the plan editor</source>
        <translation><numerusform>Recording %1 opened: its scenario %2 (%n plan segments) is in the plan editor</numerusform><numerusform>Recording %1 opened: its scenario %2 (%n plan segments) is in the plan editor</numerusform></translation>
    </message>
    <message>
        <source>Uncertainty budget…</source>
        <translation>Uncertainty budget…</translation>
    </message>
    <message>
        <source>The data ended: computing the uncertainty budget (twin runs of the plan and a Monte Carlo check)…</source>
        <translation>The data ended: computing the uncertainty budget (twin runs of the plan and a Monte Carlo check)…</translation>
    </message>
    <message>
        <source>&amp;IMU noise…</source>
        <translation>&amp;IMU noise…</translation>
    </message>
    <message>
        <source>Use IMU noise figures</source>
        <translation>Use IMU noise figures</translation>
    </message>
    <message>
        <source>&amp;Presentation mode</source>
        <translation>&amp;Presentation mode</translation>
    </message>
    <message>
        <source>◀ &amp;Previous step</source>
        <translation>◀ &amp;Previous step</translation>
    </message>
    <message>
        <source>&amp;Next step ▶</source>
        <translation>&amp;Next step ▶</translation>
    </message>
    <message>
        <source>&amp;End lesson</source>
        <translation>&amp;End lesson</translation>
    </message>
    <message>
        <source>&amp;Lessons</source>
        <translation>&amp;Lessons</translation>
    </message>
    <message>
        <source>&amp;%1. %2</source>
        <translation>&amp;%1. %2</translation>
    </message>
    <message numerus="yes">
        <source>%n step(s)</source>
        <translation><numerusform>%n step</numerusform><numerusform>%n steps</numerusform></translation>
    </message>
    <message>
        <source>No lesson %1: the lessons are 1 to %2</source>
        <translation>No lesson %1: the lessons are 1 to %2</translation>
    </message>
    <message>
        <source>Lesson %1 has no step %2: its steps are 1 to %3</source>
        <translation>Lesson %1 has no step %2: its steps are 1 to %3</translation>
    </message>
    <message>
        <source>Lesson %1, step %2: %3</source>
        <translation>Lesson %1, step %2: %3</translation>
    </message>
    <message>
        <source>Lesson %1: %2 · step %3 of %4: %5</source>
        <translation>Lesson %1: %2 · step %3 of %4: %5</translation>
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
    <message>
        <source>outside the 95 % band [%1, %2] for %3 runs</source>
        <translation>outside the 95 % band [%1, %2] for %3 runs</translation>
    </message>
    <message>
        <source>NEES [%1, %2]</source>
        <translation>NEES [%1, %2]</translation>
    </message>
    <message>
        <source>; NEES 95 % band [%1, %2]: %3 state(s) outside</source>
        <translation>; NEES 95 % band [%1, %2]: %3 states outside</translation>
    </message>
</context>
<context>
    <name>starcal::gui::NoiseDialog</name>
    <message>
        <source>Quantization</source>
        <translation>Quantization</translation>
    </message>
    <message>
        <source>White noise (ARW / VRW)</source>
        <translation>White noise (ARW / VRW)</translation>
    </message>
    <message>
        <source>Bias instability</source>
        <translation>Bias instability</translation>
    </message>
    <message>
        <source>Rate random walk</source>
        <translation>Rate random walk</translation>
    </message>
    <message>
        <source>Rate ramp</source>
        <translation>Rate ramp</translation>
    </message>
    <message>
        <source>gyro %1</source>
        <translation>gyro %1</translation>
    </message>
    <message>
        <source>accel %1</source>
        <translation>accel %1</translation>
    </message>
    <message>
        <source>never the largest term</source>
        <translation>never the largest term</translation>
    </message>
    <message>
        <source>not in the fit (its best value is 0)</source>
        <translation>not in the fit (its best value is 0)</translation>
    </message>
    <message>
        <source>the largest term at one τ only</source>
        <translation>the largest term at one τ only</translation>
    </message>
    <message>
        <source>only %1 σ above 0</source>
        <translation>only %1 σ above 0</translation>
    </message>
    <message>
        <source>too few points to fit</source>
        <translation>too few points to fit</translation>
    </message>
    <message>
        <source>Too short for the bias instability</source>
        <translation>Too short for the bias instability</translation>
    </message>
    <message>
        <source>Not static</source>
        <translation>Not static</translation>
    </message>
    <message>
        <source>Vibration</source>
        <translation>Vibration</translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation>Gaps</translation>
    </message>
    <message>
        <source>Clock jumps</source>
        <translation>Clock jumps</translation>
    </message>
    <message>
        <source>Other IMU sources</source>
        <translation>Other IMU sources</translation>
    </message>
    <message>
        <source>Damaged recording</source>
        <translation>Damaged recording</translation>
    </message>
    <message>
        <source>IMU noise</source>
        <translation>IMU noise</translation>
    </message>
    <message>
        <source>a static IMU log (text, any layout import reads) or a recording (.scr)</source>
        <translation>a static IMU log (text, any layout import reads) or a recording (.scr)</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>&amp;Browse…</translation>
    </message>
    <message>
        <source>the layout's</source>
        <translation>the layout's</translation>
    </message>
    <message>
        <source>axis map: rfu, frd, flu, a signed permutation such as y,x,-z, or 9 numbers</source>
        <translation>axis map: rfu, frd, flu, a signed permutation such as y,x,-z, or 9 numbers</translation>
    </message>
    <message>
        <source>the file's header</source>
        <translation>the file's header</translation>
    </message>
    <message>
        <source>column map: a header line for a file without one, e.g. t[s] gyro_x[deg/s] ...</source>
        <translation>column map: a header line for a file without one, e.g. t[s] gyro_x[deg/s] ...</translation>
    </message>
    <message>
        <source>&amp;Analyse</source>
        <translation>&amp;Analyse</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancel</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Log</translation>
    </message>
    <message>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>Axes</translation>
    </message>
    <message>
        <source>Columns</source>
        <translation>Columns</translation>
    </message>
    <message>
        <source>Open a static log: at least an hour for the white noise, several for the bias instability.</source>
        <translation>Open a static log: at least an hour for the white noise, several for the bias instability.</translation>
    </message>
    <message>
        <source>Warnings about the log appear here.</source>
        <translation>Warnings about the log appear here.</translation>
    </message>
    <message>
        <source>&amp;Use in scenario</source>
        <translation>&amp;Use in scenario</translation>
    </message>
    <message>
        <source>put the terms seen on all three axes into the scenario's IMU noise keys (Edit &gt; Undo takes them back)</source>
        <translation>put the terms seen on all three axes into the scenario's IMU noise keys (Edit &gt; Undo takes them back)</translation>
    </message>
    <message>
        <source>&amp;Save JSON…</source>
        <translation>&amp;Save JSON…</translation>
    </message>
    <message>
        <source>Static IMU log</source>
        <translation>Static IMU log</translation>
    </message>
    <message>
        <source>IMU logs and recordings (*.txt *.csv *.dat *.imu *.scr);;All files (*)</source>
        <translation>IMU logs and recordings (*.txt *.csv *.dat *.imu *.scr);;All files (*)</translation>
    </message>
    <message>
        <source>Save the noise report</source>
        <translation>Save the noise report</translation>
    </message>
    <message>
        <source>JSON files (*.json)</source>
        <translation>JSON files (*.json)</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>Could not write %1: %2</translation>
    </message>
    <message>
        <source>Choose a log first.</source>
        <translation>Choose a log first.</translation>
    </message>
    <message>
        <source>Reading and analysing %1…</source>
        <translation>Reading and analysing %1…</translation>
    </message>
    <message>
        <source>The log could not be analysed: %1</source>
        <translation>The log could not be analysed: %1</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelled.</translation>
    </message>
    <message>
        <source>%1: %2 samples at %3 ms over %4 h (%5), τ from %6 s to %7 s</source>
        <translation>%1: %2 samples at %3 ms over %4 h (%5), τ from %6 s to %7 s</translation>
    </message>
    <message>
        <source>Gyroscopes</source>
        <translation>Gyroscopes</translation>
    </message>
    <message>
        <source>Accelerometers</source>
        <translation>Accelerometers</translation>
    </message>
    <message>
        <source>%1 %2 (SI); the largest term for τ from %3 s to %4 s</source>
        <translation>%1 %2 (SI); the largest term for τ from %3 s to %4 s</translation>
    </message>
    <message>
        <source>; %1 m/s/√h</source>
        <translation>; %1 m/s/√h</translation>
    </message>
    <message>
        <source>not seen (&lt; %1 %2)</source>
        <translation>not seen (&lt; %1 %2)</translation>
    </message>
    <message>
        <source>not seen</source>
        <translation>not seen</translation>
    </message>
    <message>
        <source>: </source>
        <translation>: </translation>
    </message>
    <message>
        <source>No warnings: the log looks static, without gaps or clock jumps.</source>
        <translation>No warnings: the log looks static, without gaps or clock jumps.</translation>
    </message>
    <message>
        <source>Not used: %1</source>
        <translation>Not used: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n scenario key(s) set from the fit (Edit &gt; Undo takes them back).</source>
        <translation><numerusform>%n scenario key set from the fit (Edit &gt; Undo takes them back).</numerusform><numerusform>%n scenario keys set from the fit (Edit &gt; Undo takes them back).</numerusform></translation>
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
        <source>No findings.</source>
        <translation>No findings.</translation>
    </message>
    <message>
        <source>Rank %1 of 15 at the end of the plan (%2 s), %3 weak direction(s).</source>
        <translation>Rank %1 of 15 at the end of the plan (%2 s), %3 weak directions.</translation>
    </message>
    <message>
        <source>Target σ</source>
        <translation>Target σ</translation>
    </message>
    <message>
        <source>Meets</source>
        <translation>Meets</translation>
    </message>
    <message>
        <source>What-if σ</source>
        <translation>What-if σ</translation>
    </message>
    <message>
        <source>Your 1σ target for the state (double click to edit, empty = none); kept in the scenario</source>
        <translation>Your 1σ target for the state (double click to edit, empty = none); kept in the scenario</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;Target of %1: expected a 1σ value ≥ 0 in %2, got “%3”&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;Target of %1: expected a 1σ value ≥ 0 in %2, got “%3”&lt;/span&gt;</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nothing</translation>
    </message>
    <message>
        <source>without the selected segment</source>
        <translation>without the selected segment</translation>
    </message>
    <message>
        <source>the saved version</source>
        <translation>the saved version</translation>
    </message>
    <message>
        <source>a plan file…</source>
        <translation>a plan file…</translation>
    </message>
    <message>
        <source>What the What-if σ column shows</source>
        <translation>What the What-if σ column shows</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Segment</source>
        <translation>Segment</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Time</translation>
    </message>
    <message>
        <source>Without it</source>
        <translation>Without it</translation>
    </message>
    <message>
        <source>The state whose predicted final σ grows most when the segment is left out (ε, ∇, α), and by how much</source>
        <translation>The state whose predicted final σ grows most when the segment is left out (ε, ∇, α), and by how much</translation>
    </message>
    <message>
        <source>Compare with a plan</source>
        <translation>Compare with a plan</translation>
    </message>
    <message>
        <source>Plans and scenarios (*.json);;All files (*)</source>
        <translation>Plans and scenarios (*.json);;All files (*)</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;%1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;%1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>The scenario has not been saved yet: nothing to compare with.</source>
        <translation>The scenario has not been saved yet: nothing to compare with.</translation>
    </message>
    <message>
        <source>&lt;span style='color:#b00000'&gt;What-if: %1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;What-if: %1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;What-if&lt;/b&gt;: compare with</source>
        <translation>&lt;b&gt;What-if&lt;/b&gt;: compare with</translation>
    </message>
    <message>
        <source>Your target (double click to edit, empty = none)</source>
        <translation>Your target (double click to edit, empty = none)</translation>
    </message>
    <message>
        <source>From the tolerance: U = 2σ ≤ %1″ (double click to set a target of its own)</source>
        <translation>From the tolerance: U = 2σ ≤ %1″ (double click to set a target of its own)</translation>
    </message>
    <message>
        <source>No target (double click to set one)</source>
        <translation>No target (double click to set one)</translation>
    </message>
    <message>
        <source>✓ yes</source>
        <translation>✓ yes</translation>
    </message>
    <message>
        <source>✗ %1× over</source>
        <translation>✗ %1× over</translation>
    </message>
    <message>
        <source>The scenario has not been saved yet</source>
        <translation>The scenario has not been saved yet</translation>
    </message>
    <message>
        <source>Predicting the plan without each segment…</source>
        <translation>Predicting the plan without each segment…</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>not a plan: %1</source>
        <translation>not a plan: %1</translation>
    </message>
    <message>
        <source>%1 σ ×%2</source>
        <translation>%1 σ ×%2</translation>
    </message>
    <message numerus="yes">
        <source>, misses %n target(s)</source>
        <translation><numerusform>, misses %n target</numerusform><numerusform>, misses %n targets</numerusform></translation>
    </message>
    <message>
        <source>σ without seg. %1</source>
        <translation>σ without seg. %1</translation>
    </message>
    <message>
        <source>Without segment %1 the plan is %2 s shorter (%3 s).</source>
        <translation>Without segment %1 the plan is %2 s shorter (%3 s).</translation>
    </message>
    <message>
        <source>Without segment %1: %2</source>
        <translation>Without segment %1: %2</translation>
    </message>
    <message>
        <source>σ saved version</source>
        <translation>σ saved version</translation>
    </message>
    <message>
        <source>σ %1</source>
        <translation>σ %1</translation>
    </message>
    <message>
        <source>%1: %2 s, this plan %3 s.</source>
        <translation>%1: %2 s, this plan %3 s.</translation>
    </message>
    <message>
        <source>Predicting the other plan…</source>
        <translation>Predicting the other plan…</translation>
    </message>
    <message>
        <source>Select a segment to see every state without it; red: the plan loses most without the segment.</source>
        <translation>Select a segment to see every state without it; red: the plan loses most without the segment.</translation>
    </message>
    <message>
        <source>%1 (×%2)</source>
        <translation>%1 (×%2)</translation>
    </message>
    <message>
        <source>Without this cause: %1 %2 → %3 %4 (×%5)</source>
        <translation>Without this cause: %1 %2 → %3 %4 (×%5)</translation>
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
    <message>
        <source>&lt;span style='color:#b00000'&gt;Invalid plan: %1&lt;/span&gt;</source>
        <translation>&lt;span style='color:#b00000'&gt;Invalid plan: %1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>+ Point at</source>
        <translation>+ Point at</translation>
    </message>
    <message>
        <source>Add a slew that puts the boresight on a catalogue star (needs the site, epoch and catalogue)</source>
        <translation>Add a slew that puts the boresight on a catalogue star (needs the site, epoch and catalogue)</translation>
    </message>
    <message numerus="yes">
        <source>Valid plan: %n segment(s), %1 s.</source>
        <translation><numerusform>Valid plan: %n segment, %1 s.</numerusform><numerusform>Valid plan: %n segments, %1 s.</numerusform></translation>
    </message>
    <message>
        <source>Error:</source>
        <translation>Error:</translation>
    </message>
    <message>
        <source>Warning:</source>
        <translation>Warning:</translation>
    </message>
    <message numerus="yes">
        <source>Plan: %n segment(s), %1 s.</source>
        <translation><numerusform>Plan: %n segment, %1 s.</numerusform><numerusform>Plan: %n segments, %1 s.</numerusform></translation>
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
    <message>
        <source>Boresight on a catalogue star: type its id or name (HR7001, Vega), optionally ", roll 30" for a turn about the boresight in deg</source>
        <translation>Boresight on a catalogue star: type its id or name (HR7001, Vega), optionally ", roll 30" for a turn about the boresight in deg</translation>
    </message>
    <message>
        <source>→ star %1, roll %2°</source>
        <translation>→ star %1, roll %2°</translation>
    </message>
    <message>
        <source>type: expected hold, rotate, rotate_to or point_at</source>
        <translation>type: expected hold, rotate, rotate_to or point_at</translation>
    </message>
    <message>
        <source>star: expected a catalogue id or name such as HR7001, optionally ", roll 30"</source>
        <translation>star: expected a catalogue id or name such as HR7001, optionally ", roll 30"</translation>
    </message>
    <message>
        <source>roll: expected an angle in deg after the star</source>
        <translation>roll: expected an angle in deg after the star</translation>
    </message>
    <message>
        <source>Change target star</source>
        <translation>Change target star</translation>
    </message>
    <message>
        <source>row %1</source>
        <translation>row %1</translation>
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
    <name>starcal::gui::ProcedurePanel</name>
    <message>
        <source>&lt;b&gt;Step checks&lt;/b&gt; (from the gyros)</source>
        <translation>&lt;b&gt;Step checks&lt;/b&gt; (from the gyros)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Observability now&lt;/b&gt;</source>
        <translation>&lt;b&gt;Observability now&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Messages&lt;/b&gt;</source>
        <translation>&lt;b&gt;Messages&lt;/b&gt;</translation>
    </message>
    <message>
        <source>No live session</source>
        <translation>No live session</translation>
    </message>
    <message>
        <source>Start a replay or a live session to be guided through the plan.</source>
        <translation>Start a replay or a live session to be guided through the plan.</translation>
    </message>
    <message>
        <source>No guidance (the plan has no steps)</source>
        <translation>No guidance (the plan has no steps)</translation>
    </message>
    <message>
        <source>Waiting for data: %1 steps</source>
        <translation>Waiting for data: %1 steps</translation>
    </message>
    <message>
        <source>Step %1 of %2: plan complete</source>
        <translation>Step %1 of %2: plan complete</translation>
    </message>
    <message>
        <source>Plan done: hold still</source>
        <translation>Plan done: hold still</translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <translation>Step %1 of %2</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Next: end of the plan</source>
        <translation>Next: end of the plan</translation>
    </message>
    <message>
        <source>Next: %1</source>
        <translation>Next: %1</translation>
    </message>
    <message>
        <source>All bias and installation states are observable.</source>
        <translation>All bias and installation states are observable.</translation>
    </message>
    <message>
        <source>hold still for %1 s</source>
        <translation>hold still for %1 s</translation>
    </message>
    <message>
        <source>heading</source>
        <translation>heading</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>roll</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>pitch</translation>
    </message>
    <message>
        <source>the plan axis</source>
        <translation>the plan axis</translation>
    </message>
    <message>
        <source>%1 %2 deg</source>
        <translation>%1 %2 deg</translation>
    </message>
    <message>
        <source>rotate %1 at %2 deg/s now</source>
        <translation>rotate %1 at %2 deg/s now</translation>
    </message>
    <message>
        <source>turn to pitch %1, roll %2, heading %3 deg at up to %4 deg/s now</source>
        <translation>turn to pitch %1, roll %2, heading %3 deg at up to %4 deg/s now</translation>
    </message>
    <message>
        <source>step %1 (hold): %2 deg turned</source>
        <translation>step %1 (hold): %2 deg turned</translation>
    </message>
    <message>
        <source> - WARNING: the IMU moved during a hold (limit %1 deg)</source>
        <translation> - WARNING: the IMU moved during a hold (limit %1 deg)</translation>
    </message>
    <message>
        <source>step %1 (rotation): %2 deg, axis error %3 deg, peak %4 deg/s</source>
        <translation>step %1 (rotation): %2 deg, axis error %3 deg, peak %4 deg/s</translation>
    </message>
    <message>
        <source>angle %1 deg instead of %2 deg</source>
        <translation>angle %1 deg instead of %2 deg</translation>
    </message>
    <message>
        <source>axis off by %1 deg (or the wrong sense)</source>
        <translation>axis off by %1 deg (or the wrong sense)</translation>
    </message>
    <message>
        <source>peak rate %1 deg/s instead of %2 deg/s</source>
        <translation>peak rate %1 deg/s instead of %2 deg/s</translation>
    </message>
    <message>
        <source> - WARNING: not done as planned: %1</source>
        <translation> - WARNING: not done as planned: %1</translation>
    </message>
    <message>
        <source>%1 observable (sigma reduced %2-fold)</source>
        <translation>%1 observable (sigma reduced %2-fold)</translation>
    </message>
    <message>
        <source>rotate about a second axis</source>
        <translation>rotate about a second axis</translation>
    </message>
    <message>
        <source>wait for more star frames</source>
        <translation>wait for more star frames</translation>
    </message>
    <message>
        <source>hold still longer, then rotate heading</source>
        <translation>hold still longer, then rotate heading</translation>
    </message>
    <message>
        <source>tilt (roll) the IMU to separate it from the attitude error</source>
        <translation>tilt (roll) the IMU to separate it from the attitude error</translation>
    </message>
    <message>
        <source>keep the session running</source>
        <translation>keep the session running</translation>
    </message>
    <message>
        <source>%1 not observable yet: %2</source>
        <translation>%1 not observable yet: %2</translation>
    </message>
    <message>
        <source>hold still</source>
        <translation>hold still</translation>
    </message>
    <message>
        <source>turn to pitch %1, roll %2, heading %3 deg</source>
        <translation>turn to pitch %1, roll %2, heading %3 deg</translation>
    </message>
    <message>
        <source>step %1: unexpected turn of %2 deg about body (%3, %4, %5), peak %6 deg/s</source>
        <translation>step %1: unexpected turn of %2 deg about body (%3, %4, %5), peak %6 deg/s</translation>
    </message>
    <message>
        <source> - WARNING: it matches no step of the plan; expected: %1</source>
        <translation> - WARNING: it matches no step of the plan; expected: %1</translation>
    </message>
    <message>
        <source>step %1 (hold): skipped (the turn seen matches step %2)</source>
        <translation>step %1 (hold): skipped (the turn seen matches step %2)</translation>
    </message>
    <message>
        <source>step %1 (rotation): not seen</source>
        <translation>step %1 (rotation): not seen</translation>
    </message>
    <message>
        <source> - WARNING: skipped: expected %1; the turn seen (%2 deg) matches step %3</source>
        <translation> - WARNING: skipped: expected %1; the turn seen (%2 deg) matches step %3</translation>
    </message>
    <message>
        <source>, started on time</source>
        <translation>, started on time</translation>
    </message>
    <message>
        <source>, started %1 s late</source>
        <translation>, started %1 s late</translation>
    </message>
    <message>
        <source>, started %1 s early</source>
        <translation>, started %1 s early</translation>
    </message>
    <message>
        <source> (now pitch %1, roll %2, heading %3 deg: heading %4 deg to go)</source>
        <translation> (now pitch %1, roll %2, heading %3 deg: heading %4 deg to go)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Next best maneuver&lt;/b&gt; (from the covariance now)</source>
        <translation>&lt;b&gt;Next best maneuver&lt;/b&gt; (from the covariance now)</translation>
    </message>
    <message>
        <source>None yet: it follows the session's covariance, every %1 s of session time.</source>
        <translation>None yet: it follows the session's covariance, every %1 s of session time.</translation>
    </message>
    <message>
        <source>At %1 s: turn %2 %3 deg at %4 deg/s, then hold %5 s.</source>
        <translation>At %1 s: turn %2 %3 deg at %4 deg/s, then hold %5 s.</translation>
    </message>
    <message>
        <source>Predicted worst %1 sigma / initial sigma: %2 now, %3 after it (following the plan: %4, holding: %5).</source>
        <translation>Predicted worst %1 sigma / initial sigma: %2 now, %3 after it (following the plan: %4, holding: %5).</translation>
    </message>
    <message>
        <source>No turn beats holding now: keep to the plan.</source>
        <translation>No turn beats holding now: keep to the plan.</translation>
    </message>
    <message>
        <source>Checked against the plan: the prediction after it is at least as good as following the plan.</source>
        <translation>Checked against the plan: the prediction after it is at least as good as following the plan.</translation>
    </message>
    <message>
        <source>Following the plan does better over the same time: keep to the plan.</source>
        <translation>Following the plan does better over the same time: keep to the plan.</translation>
    </message>
    <message>
        <source>Table limits: axes %1, at most %2 deg/s.</source>
        <translation>Table limits: axes %1, at most %2 deg/s.</translation>
    </message>
</context>
<context>
    <name>starcal::gui::ResultBanner</name>
    <message>
        <source>running…</source>
        <translation>running…</translation>
    </message>
    <message>
        <source>no result</source>
        <translation>no result</translation>
    </message>
    <message>
        <source>The result appears when the run ends.</source>
        <translation>The result appears when the run ends.</translation>
    </message>
    <message>
        <source>Start a run (F5) to calibrate.</source>
        <translation>Start a run (F5) to calibrate.</translation>
    </message>
    <message>
        <source>   (U, k = 2)</source>
        <translation>   (U, k = 2)</translation>
    </message>
    <message>
        <source>   (U, k = 2, uncertainty budget)</source>
        <translation>   (U, k = 2, uncertainty budget)</translation>
    </message>
    <message>
        <source>Also: %1</source>
        <translation>Also: %1</translation>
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
    <message>
        <source>Checked: use these values. Unchecked: %1 (shown greyed).</source>
        <translation>Checked: use these values. Unchecked: %1 (shown greyed).</translation>
    </message>
    <message>
        <source>(choose a preset to start from)</source>
        <translation>(choose a preset to start from)</translation>
    </message>
    <message>
        <source>Replaces the whole scenario and plan with a built-in preset</source>
        <translation>Replaces the whole scenario and plan with a built-in preset</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>Preset</translation>
    </message>
    <message>
        <source>matched to the stated errors</source>
        <translation>matched to the stated errors</translation>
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
        <translation>the simulated noise</translation>
    </message>
    <message>
        <source>Q: gyro ARW</source>
        <translation>Q: gyro ARW</translation>
    </message>
    <message>
        <source>Q: accel VRW</source>
        <translation>Q: accel VRW</translation>
    </message>
    <message>
        <source>R: star noise (3σ)</source>
        <translation>R: star noise (3σ)</translation>
    </message>
    <message>
        <source>the sensor noise of each axis</source>
        <translation>the sensor noise of each axis</translation>
    </message>
    <message>
        <source>Sky (catalogue stars, point_at)</source>
        <translation>Sky (catalogue stars, point_at)</translation>
    </message>
    <message>
        <source>Elevation mask</source>
        <translation>Elevation mask</translation>
    </message>
    <message>
        <source>stars below are not seen</source>
        <translation>stars below are not seen</translation>
    </message>
    <message>
        <source>Sun exclusion</source>
        <translation>Sun exclusion</translation>
    </message>
    <message>
        <source>minimum star-Sun angle</source>
        <translation>minimum star-Sun angle</translation>
    </message>
    <message>
        <source>Moon exclusion</source>
        <translation>Moon exclusion</translation>
    </message>
    <message>
        <source>minimum star-Moon angle</source>
        <translation>minimum star-Moon angle</translation>
    </message>
    <message>
        <source>Sun below</source>
        <translation>Sun below</translation>
    </message>
    <message>
        <source>the sensor also sees by day</source>
        <translation>the sensor also sees by day</translation>
    </message>
    <message>
        <source>Pressure</source>
        <translation>Pressure</translation>
    </message>
    <message>
        <source>0 = no refraction</source>
        <translation>0 = no refraction</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>Temperature</translation>
    </message>
    <message>
        <source>Relative humidity</source>
        <translation>Relative humidity</translation>
    </message>
    <message>
        <source>(0-1)</source>
        <translation>(0-1)</translation>
    </message>
    <message>
        <source>Wavelength</source>
        <translation>Wavelength</translation>
    </message>
    <message>
        <source>UT1 − UTC</source>
        <translation>UT1 − UTC</translation>
    </message>
    <message>
        <source>ignored with an EOP file</source>
        <translation>ignored with an EOP file</translation>
    </message>
    <message>
        <source>Polar motion xp</source>
        <translation>Polar motion xp</translation>
    </message>
    <message>
        <source>Polar motion yp</source>
        <translation>Polar motion yp</translation>
    </message>
    <message>
        <source>IERS finals2000A file (optional)</source>
        <translation>IERS finals2000A file (optional)</translation>
    </message>
    <message>
        <source>EOP file</source>
        <translation>EOP file</translation>
    </message>
    <message>
        <source>ERFA refresh</source>
        <translation>ERFA refresh</translation>
    </message>
    <message>
        <source>simulated time between full ERFA contexts</source>
        <translation>simulated time between full ERFA contexts</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <source>α tolerance U (k = 2)</source>
        <translation>α tolerance U (k = 2)</translation>
    </message>
    <message>
        <source>α has converged when its expanded uncertainty U = 2σ is at most this on every axis</source>
        <translation>α has converged when its expanded uncertainty U = 2σ is at most this on every axis</translation>
    </message>
    <message>
        <source>Gyro bias instability</source>
        <translation>Gyro bias instability</translation>
    </message>
    <message>
        <source>Gyro rate random walk</source>
        <translation>Gyro rate random walk</translation>
    </message>
    <message>
        <source>Accel bias instability</source>
        <translation>Accel bias instability</translation>
    </message>
    <message>
        <source>Accel bias random walk</source>
        <translation>Accel bias random walk</translation>
    </message>
    <message>
        <source>Bias instability τ from</source>
        <translation>Bias instability τ from</translation>
    </message>
    <message>
        <source>shortest correlation time of the simulated bias instability</source>
        <translation>shortest correlation time of the simulated bias instability</translation>
    </message>
    <message>
        <source>Bias instability τ to</source>
        <translation>Bias instability τ to</translation>
    </message>
    <message>
        <source>longest correlation time of the simulated bias instability</source>
        <translation>longest correlation time of the simulated bias instability</translation>
    </message>
</context>
<context>
    <name>starcal::gui::SessionWorker</name>
    <message>
        <source>simulation (seed %1)</source>
        <translation>simulation (seed %1)</translation>
    </message>
    <message>
        <source>stopped by the operator</source>
        <translation>stopped by the operator</translation>
    </message>
    <message>
        <source>end of the plan</source>
        <translation>end of the plan</translation>
    </message>
    <message>
        <source>end of the recording (it ends in a partial record)</source>
        <translation>end of the recording (it ends in a partial record)</translation>
    </message>
    <message>
        <source>end of the recording</source>
        <translation>end of the recording</translation>
    </message>
    <message>
        <source>session stopped: %1</source>
        <translation>session stopped: %1</translation>
    </message>
    <message>
        <source>no data for the idle time</source>
        <translation>no data for the idle time</translation>
    </message>
</context>
<context>
    <name>starcal::gui::SkyPanel</name>
    <message>
        <source>Dwell</source>
        <translation>Dwell</translation>
    </message>
    <message>
        <source>Star</source>
        <translation>Star</translation>
    </message>
    <message>
        <source>V [mag]</source>
        <translation>V [mag]</translation>
    </message>
    <message>
        <source>Off boresight [°]</source>
        <translation>Off boresight [°]</translation>
    </message>
    <message>
        <source>In view [%]</source>
        <translation>In view [%]</translation>
    </message>
    <message>
        <source>Sun</source>
        <translation>Sun</translation>
    </message>
    <message>
        <source>Moon</source>
        <translation>Moon</translation>
    </message>
    <message>
        <source>%1 at %2, %3 stars to V %4 above %5°</source>
        <translation>%1 at %2, %3 stars to V %4 above %5°</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <source>This scenario simulates synthetic stars; shown here is the real sky it would see with the bundled catalogue. </source>
        <translation>This scenario simulates synthetic stars; shown here is the real sky it would see with the bundled catalogue. </translation>
    </message>
    <message>
        <source>Suggestion: </source>
        <translation>Suggestion: </translation>
    </message>
    <message>
        <source>Sky not available: %1</source>
        <translation>Sky not available: %1</translation>
    </message>
</context>
<context>
    <name>starcal::gui::SourceSelector</name>
    <message>
        <source>Simulation</source>
        <translation>Simulation</translation>
    </message>
    <message>
        <source>Replay of a recording</source>
        <translation>Replay of a recording</translation>
    </message>
    <message>
        <source>Live link</source>
        <translation>Live link</translation>
    </message>
    <message>
        <source>recording.scr</source>
        <translation>recording.scr</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>Replay a recording</translation>
    </message>
    <message>
        <source>StarCal recordings (*.scr);;All files (*)</source>
        <translation>StarCal recordings (*.scr);;All files (*)</translation>
    </message>
    <message>
        <source>Device log…</source>
        <translation>Device log…</translation>
    </message>
    <message>
        <source>What the Start button runs: the scenario's simulation, a recorded session (.scr), a device on the link set in the Link dock, or an IMU log and a star log from files</source>
        <translation>What the Start button runs: the scenario's simulation, a recorded session (.scr), a device on the link set in the Link dock, or an IMU log and a star log from files</translation>
    </message>
    <message>
        <source>Logs…</source>
        <translation>Logs…</translation>
    </message>
    <message>
        <source>Device logs</source>
        <translation>Device logs</translation>
    </message>
    <message>
        <source>An IMU log and a star log (stars, unidentified spots or tracker attitudes) as text tables (docs/formats.md, "Device logs"), with optional clock pairs. They are imported into a recording, which then runs like a replay.</source>
        <translation>An IMU log and a star log (stars, unidentified spots or tracker attitudes) as text tables (docs/formats.md, "Device logs"), with optional clock pairs. They are imported into a recording, which then runs like a replay.</translation>
    </message>
    <message>
        <source>Logs (*.txt *.csv *.log *.dat);;All files (*)</source>
        <translation>Logs (*.txt *.csv *.log *.dat);;All files (*)</translation>
    </message>
    <message>
        <source>IMU log</source>
        <translation>IMU log</translation>
    </message>
    <message>
        <source>imu.txt</source>
        <translation>imu.txt</translation>
    </message>
    <message>
        <source>Star log</source>
        <translation>Star log</translation>
    </message>
    <message>
        <source>stars.txt (stars, spots or attitudes)</source>
        <translation>stars.txt (stars, spots or attitudes)</translation>
    </message>
    <message>
        <source>Clock pairs</source>
        <translation>Clock pairs</translation>
    </message>
    <message>
        <source>optional</source>
        <translation>optional</translation>
    </message>
    <message>
        <source>auto: the file's header line, else a 7-column KF-GINS or PSINS file</source>
        <translation>auto: the file's header line, else a 7-column KF-GINS or PSINS file</translation>
    </message>
    <message>
        <source>IMU format</source>
        <translation>IMU format</translation>
    </message>
    <message>
        <source>the layout's own (KF-GINS: frd)</source>
        <translation>the layout's own (KF-GINS: frd)</translation>
    </message>
    <message>
        <source>From the IMU's axes to StarCal's m (right-forward-up): rfu, frd, ned, flu, a signed permutation such as y,x,-z, or nine numbers</source>
        <translation>From the IMU's axes to StarCal's m (right-forward-up): rfu, frd, ned, flu, a signed permutation such as y,x,-z, or nine numbers</translation>
    </message>
    <message>
        <source>IMU axes</source>
        <translation>IMU axes</translation>
    </message>
    <message>
        <source>rfu (as the sensor frame s)</source>
        <translation>rfu (as the sensor frame s)</translation>
    </message>
    <message>
        <source>From the star sensor's axes to StarCal's s, as for the IMU</source>
        <translation>From the star sensor's axes to StarCal's s, as for the IMU</translation>
    </message>
    <message>
        <source>Star axes</source>
        <translation>Star axes</translation>
    </message>
    <message>
        <source>no logs chosen</source>
        <translation>no logs chosen</translation>
    </message>
    <message>
        <source>IMU log %1
Star log %2
Clock pairs %3
IMU format %4, IMU axes %5, star axes %6</source>
        <translation>IMU log %1
Star log %2
Clock pairs %3
IMU format %4, IMU axes %5, star axes %6</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <source>the layout's</source>
        <translation>the layout's</translation>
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
        <source>%1 error/σ</source>
        <translation>%1 error/σ</translation>
    </message>
    <message>
        <source>±3 (%1)</source>
        <translation>±3 (%1)</translation>
    </message>
    <message>
        <source>|%1 error|</source>
        <translation>|%1 error|</translation>
    </message>
    <message>
        <source>3σ %1</source>
        <translation>3σ %1</translation>
    </message>
    <message>
        <source>error / σ</source>
        <translation>error / σ</translation>
    </message>
    <message>
        <source>|error|, σ [%1]</source>
        <translation>|error|, σ [%1]</translation>
    </message>
    <message>
        <source>estimate [%1]</source>
        <translation>estimate [%1]</translation>
    </message>
    <message>
        <source> (truth %1)</source>
        <translation> (truth %1)</translation>
    </message>
</context>
</TS>