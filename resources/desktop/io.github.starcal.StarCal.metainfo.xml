<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<component type="desktop-application">
  <id>io.github.starcal.StarCal</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>StarCal</name>
  <summary>SINS and star sensor calibration workbench</summary>
  <summary xml:lang="zh_CN">惯导与星敏感器标定工作台</summary>
  <description>
    <p>
      StarCal calibrates the installation of a star sensor on a strapdown inertial navigation
      system, together with the gyro drifts and accelerometer biases, with a Kalman filter on a
      rotation plan (after Xu et al. 2022). It simulates, replays recordings and runs on a live
      link, and ends every run with a verdict (PASS, FAIL or INCONCLUSIVE) and a PDF calibration
      certificate.
    </p>
    <p>
      The package holds the workbench (starcal), the command line program (starcal-cli) and a
      simulated device (starcal-simdevice).
    </p>
  </description>
  <launchable type="desktop-id">io.github.starcal.StarCal.desktop</launchable>
  <url type="homepage">https://github.com/starcal/starcal</url>
  <developer_name>StarCal maintainers</developer_name>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <provides>
    <binary>starcal</binary>
    <binary>starcal-cli</binary>
    <binary>starcal-simdevice</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-17"/>
  </releases>
</component>
