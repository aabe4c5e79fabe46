<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.auvmag.workstation</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>auvmag Workstation</name>
  <name xml:lang="fr">Station de travail auvmag</name>
  <summary>Calibrate AUV magnetometer logs and map magnetic anomalies</summary>
  <summary xml:lang="fr">Étalonner les magnétomètres d'AUV et cartographier les anomalies magnétiques</summary>
  <description>
    <p>
      The auvmag workstation turns raw magnetometer dive logs of autonomous underwater vehicles
      into magnetic anomaly maps. It loads a dive log, finds the calibration manoeuvres (figures
      of merit), fits the 9-parameter scalar calibration against the IGRF-14, low-passes and
      levels the profiles, reviews the crossovers and grids the anomaly.
    </p>
    <ul>
      <li>Track map coloured by any channel, with crossovers and targets</li>
      <li>Calibration parameters with their uncertainty and cross-validation between manoeuvres</li>
      <li>Crossover statistics per field and per profile</li>
      <li>GeoTIFF grids and GeoPackage tracks, as the auvmag command line writes them</li>
    </ul>
  </description>
  <launchable type="desktop-id">auvmag-workstation.desktop</launchable>
  <provides>
    <binary>auvmag</binary>
    <binary>auvmag-workstation</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Geoscience</category>
  </categories>
  <keywords>
    <keyword>magnetometer</keyword>
    <keyword>AUV</keyword>
    <keyword>IGRF</keyword>
    <keyword>hydrography</keyword>
  </keywords>
  <developer_name>auvmag developers</developer_name>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13"/>
  </releases>
</component>
