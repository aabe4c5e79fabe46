<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr">
<context>
    <name>CrossoverReviewWidget</name>
    <message>
        <location filename="../widgets/crossovers/CrossoverReviewWidget.cpp" line="+22"/>
        <source>—</source>
        <translation>—</translation>
    </message>
</context>
<context>
    <name>FitWords</name>
    <message numerus="yes">
        <location filename="../widgets/render/FitWords.cpp" line="+9"/>
        <source>converged after %n iteration(s)</source>
        <translation>
            <numerusform>a convergé après %n itération</numerusform>
            <numerusform>a convergé après %n itérations</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>stopped after %n iteration(s) without converging</source>
        <translation>
            <numerusform>s’est arrêté après %n itération sans converger</numerusform>
            <numerusform>s’est arrêté après %n itérations sans converger</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <location line="+6"/>
        <source>failed after %n iteration(s)</source>
        <translation>
            <numerusform>a échoué après %n itération</numerusform>
            <numerusform>a échoué après %n itérations</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="-3"/>
        <source>cancelled after %n iteration(s)</source>
        <translation>
            <numerusform>a été annulé après %n itération</numerusform>
            <numerusform>a été annulé après %n itérations</numerusform>
        </translation>
    </message>
    <message>
        <location line="+10"/>
        <source>good</source>
        <translation>bonne</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>poor</source>
        <translation>médiocre</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>failed</source>
        <translation>échec</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Quality: %1.</source>
        <translation>Qualité : %1.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>figure-8</source>
        <translation>huit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>spins</source>
        <translation>tours</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>squares</source>
        <translation>carrés</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>other</source>
        <translation>autre</translation>
    </message>
</context>
<context>
    <name>ParameterDisplay</name>
    <message>
        <location filename="../widgets/calibration/ParameterDisplay.cpp" line="+11"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nT</source>
        <translation>nT</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../app/workstation/main.cpp" line="+28"/>
        <source>Quit as soon as the window is shown (a start-up check).</source>
        <translation>Quitter dès que la fenêtre est affichée (vérification du démarrage).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Open the project or log, run its steps, save a PNG of the window to FILE, print the timings and memory on stdout and exit.</source>
        <translation>Ouvrir le projet ou le journal, exécuter ses étapes, enregistrer une image PNG de la fenêtre dans FICHIER, afficher les durées et la mémoire sur la sortie standard et quitter.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Window size for --screenshot (default 1600x1000).</source>
        <translation>Taille de la fenêtre pour --screenshot (par défaut 1600x1000).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>WxH</source>
        <translation>LxH</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Calibrate AUV magnetometer dive logs and map their magnetic anomalies.</source>
        <translation>Étalonner les magnétomètres des journaux de plongée d&apos;AUV et cartographier leurs anomalies magnétiques.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>[LOG...|PROJECT]</source>
        <translation>[JOURNAL...|PROJET]</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Format file describing the CSV layout.</source>
        <translation>Fichier de format décrivant la structure du CSV.</translation>
    </message>
    <message>
        <location line="-27"/>
        <location line="+28"/>
        <source>FILE</source>
        <translation>FICHIER</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>CSV files of one dive log, or a project or campaign file (.json).</source>
        <translation>Fichiers CSV d&apos;un journal de plongée, ou un fichier de projet ou de campagne (.json).</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>auvmag workstation</source>
        <translation>Station de travail auvmag</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the 3-D and map views need OpenGL 3.2: %1; start it on a desktop with OpenGL (Mesa&apos;s llvmpipe will do), or use the auvmag command line</source>
        <translation>les vues 3D et carte exigent OpenGL 3.2 : %1 ; lancez-le sur un bureau doté d&apos;OpenGL (le llvmpipe de Mesa suffit) ou utilisez la ligne de commande auvmag</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Recover Unsaved Work</source>
        <translation>Récupérer le travail non enregistré</translation>
    </message>
    <message>
        <location filename="../app/workstation/ScriptedRun.cpp" line="+87"/>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <location filename="../widgets/render/ReportMapChapter.cpp" line="+33"/>
        <source>Raw anomaly map</source>
        <translation>Carte de l&apos;anomalie brute</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Uncalibrated total field minus IGRF-14 (tmi_raw − igrf_f), levelled by the median of each profile.</source>
        <translation>Champ total non étalonné moins l&apos;IGRF-14 (tmi_raw − igrf_f), nivelé par la médiane de chaque profil.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Calibrated anomaly map</source>
        <translation>Carte de l&apos;anomalie étalonnée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrated, low-passed total field minus IGRF-14, levelled by the median of each profile (the processed anomaly).</source>
        <translation>Champ total étalonné et filtré passe-bas moins l&apos;IGRF-14, nivelé par la médiane de chaque profil (l&apos;anomalie traitée).</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportPage.cpp" line="+47"/>
        <source>QA report — %1</source>
        <translation>Rapport de contrôle qualité — %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <location filename="../widgets/render/ReportSummaryRows.cpp" line="+40"/>
        <source>auvmag %1</source>
        <translation>auvmag %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Page %1</source>
        <translation>Page %1</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignSummaryChapter.cpp" line="+20"/>
        <location filename="../widgets/render/ReportTitleChapter.cpp" line="+18"/>
        <source>Summary</source>
        <translation>Synthèse</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportTitleChapter.cpp" line="+1"/>
        <source>Magnetic survey QA report</source>
        <translation>Rapport de contrôle qualité du levé magnétique</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Files</source>
        <translation>Fichiers</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>What the run read and wrote, as run.json in the output folder lists them: a copy is the same file when its SHA-256 (sha256sum) is the one here.</source>
        <translation>Ce que le traitement a lu et écrit, tel que run.json le liste dans le dossier de sortie : une copie est le même fichier quand son SHA-256 (sha256sum) est celui-ci.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>File</source>
        <translation>Fichier</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Bytes</source>
        <translation>Octets</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>SHA-256</source>
        <translation>SHA-256</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>not given in the project</source>
        <translation>non renseigné dans le projet</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportSummaryRows.cpp" line="-22"/>
        <source>Client</source>
        <translation>Client</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Vehicle</source>
        <translation>Véhicule</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Magnetometer</source>
        <translation>Magnétomètre</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportTitleChapter.cpp" line="+1"/>
        <source>Project file</source>
        <translation>Fichier de projet</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignSummaryChapter.cpp" line="+4"/>
        <location line="+35"/>
        <source>Dives</source>
        <translation>Plongées</translation>
    </message>
    <message>
        <location line="-34"/>
        <source>Each dive is run as a project of its own into its folder; the campaign&apos;s crossovers, levelling and mosaic are computed on their products.</source>
        <translation>Chaque plongée est traitée comme un projet à part entière dans son propre dossier&#xa0;; les recoupements, le nivellement et la mosaïque de la campagne sont calculés sur leurs produits.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Duration (h)</source>
        <translation>Durée (h)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>own FoMs (%1)</source>
        <translation>ses propres FoM (%1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>from dive %1</source>
        <translation>de la plongée %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>params file %1</source>
        <translation>fichier de paramètres %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>not given in the campaign</source>
        <translation>non renseigné dans la campagne</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Campaign file</source>
        <translation>Fichier de campagne</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportSummaryRows.cpp" line="+5"/>
        <source>Survey dates (UTC)</source>
        <translation>Dates du levé (UTC)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 to %2 (%3 h)</source>
        <translation>du %1 au %2 (%3 h)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Area (WGS84)</source>
        <translation>Zone (WGS84)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>latitude %1° to %2°, longitude %3° to %4°</source>
        <translation>latitude de %1° à %2°, longitude de %3° à %4°</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignSummaryChapter.cpp" line="+3"/>
        <source>Mosaic extent (UTM, EPSG:%1)</source>
        <translation>Emprise de la mosaïque (UTM, EPSG:%1)</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportTitleChapter.cpp" line="+2"/>
        <source>Map extent (UTM, EPSG:%1)</source>
        <translation>Emprise de la carte (UTM, EPSG:%1)</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportSummaryRows.cpp" line="+7"/>
        <source>easting %1 to %2 m, northing %3 to %4 m</source>
        <translation>abscisse de %1 à %2 m, ordonnée de %3 à %4 m</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportCleaningTables.cpp" line="+23"/>
        <source>Cleaning</source>
        <translation>Nettoyage</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No cleaning: every sample was processed as recorded.</source>
        <translation>Aucun nettoyage : chaque échantillon a été traité tel qu’enregistré.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>left out</source>
        <translation>écartés</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>interpolated</source>
        <translation>interpolés</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Spikes in %1</source>
        <translation>Pics dans %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>threshold %1 nT, up to %2 samples wide, %3</source>
        <translation>seuil %1 nT, jusqu’à %2 échantillons de large, %3</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Spikes by hand</source>
        <translation>Pics à la main</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 found but kept, %2 marked by the analyst (%3)</source>
        <translation>%1 trouvés mais gardés, %2 marqués par l’analyste (%3)</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignSummaryChapter.cpp" line="-24"/>
        <location line="+25"/>
        <location filename="../widgets/render/ReportCleaningTables.cpp" line="+8"/>
        <location line="+48"/>
        <location filename="../widgets/render/ReportTablesChapter.cpp" line="+49"/>
        <location filename="../widgets/render/ReportTitleChapter.cpp" line="+1"/>
        <source>Samples</source>
        <translation>Échantillons</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportCleaningTables.cpp" line="-48"/>
        <source>Settings and result</source>
        <translation>Réglages et résultat</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 s, set by hand</source>
        <translation>%1 s, fixé à la main</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>not estimated: no line with neighbours flown the other way; none applied</source>
        <translation>non estimé : aucune ligne dont les voisines sont parcourues en sens inverse ; aucun appliqué</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>estimated %1 ± %2 s (1σ) from %3 lines; %4 s applied</source>
        <translation>estimé %1 ± %2 s (1σ) sur %3 lignes ; %4 s appliqué</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Magnetometer lag</source>
        <translation>Retard du magnétomètre</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 at the ends</source>
        <translation>%1 aux extrémités</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 to %2</source>
        <translation>%1 à %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>polygon of %1 vertices</source>
        <translation>polygone de %1 sommets</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Time</source>
        <translation>Temps</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Area</source>
        <translation>Zone</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Range</source>
        <translation>Plage</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Mask</source>
        <translation>Masque</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Reason</source>
        <translation>Raison</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Extent</source>
        <translation>Étendue</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportTitleChapter.cpp" line="+3"/>
        <source>Sensor and navigation logs</source>
        <translation>Journaux du capteur et de navigation</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibration model</source>
        <translation>Modèle d&apos;étalonnage</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Olsen 9-parameter scalar calibration (S, u, O) against %1</source>
        <translation>Étalonnage scalaire à 9 paramètres d&apos;Olsen (S, u, O) par rapport à %1</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+44"/>
        <location filename="../widgets/render/ReportTitleChapter.cpp" line="+2"/>
        <source>Calibration manoeuvres</source>
        <translation>Manœuvres d&apos;étalonnage</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportSummaryRows.cpp" line="+6"/>
        <source>Software</source>
        <translation>Logiciel</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Report generated (UTC)</source>
        <translation>Rapport généré le (UTC)</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignSummaryChapter.cpp" line="-39"/>
        <location filename="../widgets/render/ReportTitleChapter.cpp" line="-36"/>
        <source>Item</source>
        <translation>Élément</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Magnetic campaign QA report</source>
        <translation>Rapport qualité de la campagne magnétique</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../widgets/render/ReportParametersChapter.cpp" line="+48"/>
        <location filename="../widgets/render/ReportTitleChapter.cpp" line="+0"/>
        <location line="+19"/>
        <source>Value</source>
        <translation>Valeur</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportTitleChapter.cpp" line="-5"/>
        <source>Settings used</source>
        <translation>Réglages utilisés</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Every key of the project file as it was run (paths relative to the project file).</source>
        <translation>Chaque clé du fichier de projet telle qu&apos;exécutée (chemins relatifs au fichier de projet).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Setting</source>
        <translation>Réglage</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportFomChapter.cpp" line="+31"/>
        <source>Calibration manoeuvre %1</source>
        <translation>Manœuvre d&apos;étalonnage %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibration manoeuvre %1 of %2</source>
        <translation>Manœuvre d&apos;étalonnage %1 sur %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 to %2 (%3 s), %4 samples in the fit; heading coverage %5°; footprint %6 m; pitch %7° to %8°, roll %9° to %10°.</source>
        <translation>De %1 à %2 (%3 s), %4 échantillons dans l&apos;ajustement&#xa0;; couverture en cap %5°&#xa0;; emprise %6 m&#xa0;; tangage de %7° à %8°, roulis de %9° à %10°.</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Track</source>
        <translation>Trajectoire</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>East (m)</source>
        <translation>Est (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>North (m)</source>
        <translation>Nord (m)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>start</source>
        <translation>début</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Heading (°)</source>
        <translation>Cap (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pitch (°)</source>
        <translation>Tangage (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll (°)</source>
        <translation>Roulis (°)</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+30"/>
        <source>Time since start (s)</source>
        <translation>Temps depuis le début (s)</translation>
    </message>
    <message>
        <location line="-15"/>
        <source>Before calibration</source>
        <translation>Avant étalonnage</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>F − F_ref, raw (nT)</source>
        <translation>F − F_ref, brut (nT)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>After calibration</source>
        <translation>Après étalonnage</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>F − F_ref, calibrated (nT)</source>
        <translation>F − F_ref, étalonné (nT)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1: STD %2 nT, peak-to-peak %3 nT</source>
        <translation>%1&#xa0;: écart-type %2 nT, crête à crête %3 nT</translation>
    </message>
    <message>
        <location line="-78"/>
        <source>STD %1 → %2 nT, peak-to-peak %3 → %4 nT, heading effect %5 → %6 nT (before → after calibration, final parameters).</source>
        <translation>Écart-type %1 → %2 nT, crête à crête %3 → %4 nT, effet de cap %5 → %6 nT (avant → après étalonnage, paramètres finaux).</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportParametersChapter.cpp" line="+16"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportMapFrame.cpp" line="+130"/>
        <location filename="../widgets/render/ReportParametersChapter.cpp" line="+1"/>
        <source>nT</source>
        <translation>nT</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportParametersChapter.cpp" line="-46"/>
        <source>Calibration parameters</source>
        <translation>Paramètres d&apos;étalonnage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Final calibration parameters</source>
        <translation>Paramètres d&apos;étalonnage finaux</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Model H_mes = S·P·H + O (Olsen et al. 2003). Reference: %1. Solution: %2 (strategy %3). Residual RMS %4 nT over %5 samples; the fit %6.</source>
        <translation>Modèle H_mes = S·P·H + O (Olsen et al. 2003). Référence : %1. Solution : %2 (stratégie %3). Résidu RMS %4 nT sur %5 échantillons ; l’ajustement %6.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Quality verdict: %1</source>
        <translation>Verdict de qualité : %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Residual RMS of F − F_ref: %1 nT uncalibrated, %2 nT with the offsets alone, %3 nT calibrated; sensor noise %4 nT (from sample-to-sample steps).</source>
        <translation>Résidu RMS de F − F_ref : %1 nT sans calibration, %2 nT avec les seuls offsets, %3 nT calibré ; bruit du capteur %4 nT (d’après les pas d’un échantillon au suivant).</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>(none)</source>
        <translation>(aucune)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not determined: held at its prior</source>
        <translation>non déterminé&#xa0;: maintenu à sa valeur a priori</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>determined</source>
        <translation>déterminé</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Parameter</source>
        <translation>Paramètre</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>σ (1 sigma)</source>
        <translation>σ (1 sigma)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Unit</source>
        <translation>Unité</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../widgets/render/ReportTargetChapter.cpp" line="+92"/>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibration warnings</source>
        <translation>Avertissements de l&apos;étalonnage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>None.</source>
        <translation>Aucun.</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportStabilityChapter.cpp" line="+24"/>
        <source>Parameter stability</source>
        <translation>Stabilité des paramètres</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Parameters fitted on each manoeuvre</source>
        <translation>Paramètres ajustés sur chaque manœuvre</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Each manoeuvre fitted on its own: value ± 1 σ per manoeuvre (red: flagged as inconsistent), the final solution as a dashed line (Oehler et al. 2024, Fig. 11).</source>
        <translation>Chaque manœuvre ajustée seule&#xa0;: valeur ± 1 σ par manœuvre (en rouge&#xa0;: signalée comme incohérente), la solution finale en tirets (Oehler et al. 2024, fig. 11).</translation>
    </message>
    <message>
        <location line="+36"/>
        <location filename="../widgets/render/ReportTablesChapter.cpp" line="+0"/>
        <source>FoM</source>
        <translation>FoM</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Cross-validation</source>
        <translation>Validation croisée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>STD of F_cal − F_ref (nT) on each manoeuvre (columns) with the parameters fitted on each manoeuvre (rows). Selected: FoM %1; final solution: %2.</source>
        <translation>Écart-type de F_cal − F_ref (nT) sur chaque manœuvre (colonnes) avec les paramètres ajustés sur chaque manœuvre (lignes). Retenue&#xa0;: FoM %1&#xa0;; solution finale&#xa0;: %2.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Fitted on</source>
        <translation>Ajusté sur</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>on FoM %1</source>
        <translation>sur la FoM %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>FoM %1 (flagged)</source>
        <translation>FoM %1 (signalée)</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+120"/>
        <location filename="../widgets/render/ReportStabilityChapter.cpp" line="+1"/>
        <source>FoM %1</source>
        <translation>FoM %1</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportStabilityChapter.cpp" line="+7"/>
        <source>FoM %1 flagged: %2</source>
        <translation>FoM %1 signalée&#xa0;: %2</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignTablesChapter.cpp" line="+20"/>
        <location filename="../widgets/render/ReportTablesChapter.cpp" line="-25"/>
        <source>Tables</source>
        <translation>Tableaux</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Table 1: calibration manoeuvres of each dive</source>
        <translation>Tableau 1&#xa0;: manœuvres d&apos;étalonnage de chaque plongée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>F − F_ref on each FoM before and after the dive&apos;s calibration, as in each dive&apos;s params.json.</source>
        <translation>F − F_ref sur chaque FoM avant et après l&apos;étalonnage de la plongée, tels que dans le params.json de chaque plongée.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Dive %1</source>
        <translation>Plongée %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No manoeuvre was fitted.</source>
        <translation>Aucune manœuvre n&apos;a été ajustée.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Calibrated with the parameters of dive %1 (its Table 1).</source>
        <translation>Étalonnée avec les paramètres de la plongée %1 (voir son tableau 1).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Calibrated with the parameters of %1, applied as they are: no manoeuvre fitted.</source>
        <translation>Étalonnée avec les paramètres de %1, appliqués tels quels&#xa0;: aucune manœuvre ajustée.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Table 2: crossover differences across the campaign</source>
        <translation>Tableau 2&#xa0;: écarts aux recoupements sur toute la campagne</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Intra-dive: both profiles of the same dive; inter-dive: of two dives. The two add up to all crossings.</source>
        <translation>Intra-plongée&#xa0;: les deux profils sont de la même plongée&#xa0;; inter-plongées&#xa0;: de deux plongées. Les deux réunis donnent tous les recoupements.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>all</source>
        <translation>tous</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>intra-dive</source>
        <translation>intra-plongée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inter-dive</source>
        <translation>inter-plongées</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Crossings of</source>
        <translation>Recoupements</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportTablesChapter.cpp" line="+43"/>
        <source>Table 1: calibration manoeuvres</source>
        <translation>Tableau 1&#xa0;: manœuvres d&apos;étalonnage</translation>
    </message>
    <message>
        <location line="-22"/>
        <location line="+1"/>
        <location line="+1"/>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignSummaryChapter.cpp" line="+14"/>
        <location filename="../widgets/render/ReportTablesChapter.cpp" line="+2"/>
        <source>Start (UTC)</source>
        <translation>Début (UTC)</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportTablesChapter.cpp" line="+0"/>
        <source>Duration (s)</source>
        <translation>Durée (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max heading effect raw → cal (nT)</source>
        <translation>Effet de cap max. brut → étalonné (nT)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>STD vs reference raw → cal (nT)</source>
        <translation>Écart-type / référence brut → étalonné (nT)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Peak-to-peak raw → cal (nT)</source>
        <translation>Crête à crête brut → étalonné (nT)</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Table 2: crossover differences</source>
        <translation>Tableau 2&#xa0;: écarts aux recoupements</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignTablesChapter.cpp" line="+0"/>
        <location filename="../widgets/render/ReportTablesChapter.cpp" line="+4"/>
        <source>Field</source>
        <translation>Champ</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportTablesChapter.cpp" line="-20"/>
        <location line="+54"/>
        <source>Crossings</source>
        <translation>Recoupements</translation>
    </message>
    <message>
        <location line="-54"/>
        <source>STD (nT)</source>
        <translation>Écart-type (nT)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max |difference| (nT)</source>
        <translation>|Écart| max. (nT)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Mean (nT)</source>
        <translation>Moyenne (nT)</translation>
    </message>
    <message>
        <location line="-29"/>
        <source>Crossover differences</source>
        <translation>Écarts aux recoupements</translation>
    </message>
    <message>
        <location line="+68"/>
        <source>%1: %2 crossings, STD %3 nT</source>
        <translation>%1&#xa0;: %2 recoupements, écart-type %3 nT</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Crossover difference (nT)</source>
        <translation>Écart au recoupement (nT)</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportMapChapter.cpp" line="-7"/>
        <source>Colours saturate at the 2nd and 98th percentiles of both maps: %1 to %2 nT.</source>
        <translation>Les couleurs saturent aux 2e et 98e centiles des deux cartes&#xa0;: de %1 à %2 nT.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Calibrated, low-passed total field minus IGRF-14, levelled profile against profile from their crossings (tie-line levelling): the delivered GeoTIFF.</source>
        <translation>Champ total étalonné, filtré passe-bas, moins l’IGRF-14, nivelé profil contre profil à partir de leurs croisements (nivellement par lignes de contrôle)&#xa0;: le GeoTIFF livré.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The field %1 as gridded for the delivered GeoTIFF.</source>
        <translation>Le champ %1, tel que maillé pour le GeoTIFF livré.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delivered grid: %1</source>
        <translation>Grille livrée&#xa0;: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Colours saturate at its 2nd and 98th percentiles: %1 to %2 nT.</source>
        <translation>Les couleurs saturent à ses 2e et 98e centiles&#xa0;: de %1 à %2 nT.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Map of the targets</source>
        <translation>Carte des cibles</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The delivered grid (%1) with every target by its number (circles: dipoles; lines: linear features) and the known targets (crosses, named). Colours saturate at %2 and %3 nT.</source>
        <translation>La grille livrée (%1) avec chaque cible sous son numéro (cercles&#xa0;: dipôles&#xa0;; lignes&#xa0;: structures linéaires) et les cibles connues (croix, nommées). Couleurs saturées à %2 et %3 nT.</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignMapChapter.cpp" line="+36"/>
        <location filename="../widgets/render/ReportMapChapter.cpp" line="+23"/>
        <source>No grid.</source>
        <translation>Pas de grille.</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportMapChapter.cpp" line="+11"/>
        <source>%1 targets detected, %2 known</source>
        <translation>%1 cibles détectées, %2 connues</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 targets</source>
        <translation>%1 cibles</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 × %2 cells of %3 m (EPSG:%4), gridded field %5; %6. Arrow: UTM grid north.</source>
        <translation>%1 × %2 mailles de %3 m (EPSG:%4), champ maillé %5&#xa0;; %6. Flèche&#xa0;: nord du quadrillage UTM.</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportMapFrame.cpp" line="-74"/>
        <source>Easting (m), UTM zone %1%2</source>
        <translation>Abscisse (m), zone UTM %1%2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Northing (m)</source>
        <translation>Ordonnée (m)</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="-143"/>
        <location line="+1"/>
        <source>Processing chain</source>
        <translation>Chaîne de traitement</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no</source>
        <translation>non</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Read the logs</source>
        <translation>Lecture des journaux</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 files, %2 samples; streams interpolated onto the magnetometer times, gaps longer than %3 s left empty; strict: %4; format file: %5</source>
        <translation>%1 fichiers, %2 échantillons&#xa0;; flux interpolés aux instants du magnétomètre, lacunes de plus de %3 s laissées vides&#xa0;; strict&#xa0;: %4&#xa0;; fichier de format&#xa0;: %5</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+12"/>
        <location line="+26"/>
        <source>none</source>
        <translation>aucun</translation>
    </message>
    <message>
        <location line="-35"/>
        <source>%1 manoeuvres (%2)</source>
        <translation>%1 manœuvres (%2)</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>1 manoeuvre (%1)</source>
        <translation>1 manœuvre (%1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>detected in the log</source>
        <translation>détectées dans le journal</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>listed in the project</source>
        <translation>listées dans le projet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibration fit</source>
        <translation>Ajustement de l&apos;étalonnage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Olsen 9 parameters by least squares against %1; loss %2 (Huber scale %3 nT); strategy %4; solution %5</source>
        <translation>9 paramètres d&apos;Olsen par moindres carrés par rapport à %1&#xa0;; perte %2 (échelle de Huber %3 nT)&#xa0;; stratégie %4&#xa0;; solution %5</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Huber</source>
        <translation>Huber</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Apply the calibration</source>
        <translation>Application de l&apos;étalonnage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>H_cal = P⁻¹ S⁻¹ (H_mes − O) at every sample: tmi_raw = |H_mes|, tmi_cal = |H_cal|</source>
        <translation>H_cal = P⁻¹ S⁻¹ (H_mes − O) en chaque échantillon&#xa0;: tmi_raw = |H_mes|, tmi_cal = |H_cal|</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reference field</source>
        <translation>Champ de référence</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IGRF-14 total intensity at each sample&apos;s position, depth and time (igrf_f)</source>
        <translation>Intensité totale de l&apos;IGRF-14 à la position, l&apos;immersion et l&apos;heure de chaque échantillon (igrf_f)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Low-pass filter</source>
        <translation>Filtre passe-bas</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>zero-phase Butterworth, order %1, cutoff %2 Hz, at %3 Hz sampling; %4 segments filtered, %5 samples left unfiltered (tmi_filt)</source>
        <translation>Butterworth à phase nulle, ordre %1, coupure %2 Hz, échantillonnage à %3 Hz&#xa0;; %4 segments filtrés, %5 échantillons non filtrés (tmi_filt)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Base station</source>
        <translation>Station de base</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>external variation from %1 subtracted</source>
        <translation>variation externe d&apos;après %1 soustraite</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignMapChapter.cpp" line="+109"/>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+3"/>
        <source>Profiles</source>
        <translation>Profils</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+1"/>
        <source>%1 profiles (%2), %3 samples on profiles</source>
        <translation>%1 profils (%2), %3 échantillons sur les profils</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the log&apos;s line column</source>
        <translation>colonne line du journal</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>found from the track</source>
        <translation>déterminés d&apos;après la trajectoire</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignMapChapter.cpp" line="-97"/>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+2"/>
        <source>Levelling</source>
        <translation>Nivellement</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+15"/>
        <location line="+65"/>
        <location filename="../widgets/render/ReportTargetChapter.cpp" line="-72"/>
        <location line="+1"/>
        <source>Targets</source>
        <translation>Cibles</translation>
    </message>
    <message>
        <location line="-55"/>
        <source>local maxima of the grid&apos;s analytic signal above %1 nT/m (%2 × its robust noise %3 nT/m, or as set), at least %4 m apart; a point dipole and a background plane fitted to the %5 samples within %6 m of each pick; %7 targets</source>
        <translation>maxima locaux du signal analytique de la grille au-dessus de %1 nT/m (%2 × son bruit robuste %3 nT/m, ou la valeur donnée), distants d&apos;au moins %4 m&#xa0;; un dipôle ponctuel et un plan de fond ajustés aux échantillons de %5 à moins de %6 m de chaque pointé&#xa0;; %7 cibles</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>anomaly = tmi_filt − igrf_f − the median of the same over its profile</source>
        <translation>anomalie = tmi_filt − igrf_f − la médiane de cette différence sur son profil</translation>
    </message>
    <message>
        <location line="-31"/>
        <location line="+75"/>
        <source>Crossovers</source>
        <translation>Recoupements</translation>
    </message>
    <message>
        <location line="-74"/>
        <source>differences at every crossing of two profiles, for %1</source>
        <translation>écarts à chaque recoupement de deux profils, pour %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Grid</source>
        <translation>Grille</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 of %2, cells of %3 m, no data beyond %4 m from a sample, EPSG:%5, %6 × %7 cells</source>
        <translation>%1 de %2, mailles de %3 m, pas de données au-delà de %4 m d&apos;un échantillon, EPSG:%5, %6 × %7 mailles</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Products</source>
        <translation>Produits</translation>
    </message>
    <message>
        <location line="-83"/>
        <source>Step</source>
        <translation>Étape</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../widgets/render/ReportCleaningTables.cpp" line="-48"/>
        <source>What</source>
        <translation>Opération</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Parameters</source>
        <translation>Paramètres</translation>
    </message>
    <message>
        <location line="+102"/>
        <source>the offsets summing to 0</source>
        <translation>la somme des décalages nulle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>profile %1 held at 0</source>
        <translation>profil %1 maintenu à 0</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>anomaly_lev = tmi_filt − igrf_f − base_var − its profile&apos;s tie-line correction (%1 per profile, %2, least squares on the crossings)</source>
        <translation>anomaly_lev = tmi_filt − igrf_f − base_var − la correction de son profil par les lignes de contrôle (%1 par profil, %2, moindres carrés sur les croisements)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>grid micro-levelled: corrugation shorter than %1 m across the lines and longer than %2 m along them removed</source>
        <translation>grille micro-nivelée&#xa0;: ondulation plus courte que %1 m en travers des lignes et plus longue que %2 m le long d’elles retirée</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignMapChapter.cpp" line="-23"/>
        <source>Mosaic: %1</source>
        <translation>Mosaïque&#xa0;: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Every dive&apos;s profiles gridded as one map. Colours saturate at its 2nd and 98th percentiles: %1 to %2 nT.</source>
        <translation>Les profils de toutes les plongées maillés en une seule carte. Les couleurs saturent à ses 2e et 98e centiles&#xa0;: de %1 à %2 nT.</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>%1 × %2 cells of %3 m (EPSG:%4), gridded field %5. Arrow: UTM grid north.</source>
        <translation>%1 × %2 mailles de %3 m (EPSG:%4), champ maillé %5. Flèche&#xa0;: nord du quadrillage UTM.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Dive tracks</source>
        <translation>Trajets des plongées</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Every dive&apos;s profiles in its colour over the mosaic&apos;s cells (grey), in dive order: a later dive&apos;s lines cover an earlier one&apos;s where they were flown again.</source>
        <translation>Les profils de chaque plongée dans sa couleur sur les mailles de la mosaïque (en gris), dans l&apos;ordre des plongées&#xa0;: les lignes d&apos;une plongée ultérieure recouvrent celles d&apos;une plongée antérieure là où elles ont été reparcourues.</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>Levelling corrections</source>
        <translation>Corrections de nivellement</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Levelling is off: the mosaic is of %1 as each dive processed it.</source>
        <translation>Nivellement désactivé&#xa0;: la mosaïque est celle de %1 tel que chaque plongée l&apos;a traité.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the offsets sum to zero</source>
        <translation>la somme des décalages est nulle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>profile %1 held at zero</source>
        <translation>profil %1 maintenu à zéro</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tie-line levelling of every profile of every dive together (model: %1; %2). Residual crossover STD %3 nT before, %4 nT after, over %5 crossings.</source>
        <translation>Nivellement par traverses de tous les profils de toutes les plongées ensemble (modèle&#xa0;: %1&#xa0;; %2). Écart type des recoupements du résidu&#xa0;: %3 nT avant, %4 nT après, sur %5 recoupements.</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+23"/>
        <location filename="../widgets/render/CampaignSummaryChapter.cpp" line="+0"/>
        <source>Dive</source>
        <translation>Plongée</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Solved</source>
        <translation>Résolus</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Mean offset (nT)</source>
        <translation>Décalage moyen (nT)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max |offset| (nT)</source>
        <translation>|Décalage| max (nT)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Max |drift| (nT/h)</source>
        <translation>|Dérive| max (nT/h)</translation>
    </message>
    <message>
        <location line="+7"/>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+9"/>
        <source>Warnings</source>
        <translation>Avertissements</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+1"/>
        <source>Every warning raised</source>
        <translation>Tous les avertissements émis</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Campaign</source>
        <translation>Campagne</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Merge</source>
        <translation>Fusion</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+2"/>
        <source>No warning was raised.</source>
        <translation>Aucun avertissement n&apos;a été émis.</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignSummaryChapter.cpp" line="+0"/>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+12"/>
        <source>Logs</source>
        <translation>Journaux</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+2"/>
        <source>Calibration</source>
        <translation>Étalonnage</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+4"/>
        <source>Processing</source>
        <translation>Traitement</translation>
    </message>
    <message>
        <location filename="../widgets/render/CampaignMapChapter.cpp" line="+3"/>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="-13"/>
        <source>Stage</source>
        <translation>Étape</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../widgets/render/ReportChainChapter.cpp" line="+0"/>
        <source>Warning</source>
        <translation>Avertissement</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportPdf.cpp" line="+60"/>
        <source>Magnetic survey QA report — %1</source>
        <translation>Rapport de contrôle qualité du levé magnétique — %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Magnetic campaign QA report — %1</source>
        <translation>Rapport qualité de la campagne magnétique — %1</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportTargetChapter.cpp" line="+16"/>
        <source>%1 targets picked at the maxima of the analytic signal of the grid above %2 nT/m (robust noise %3 nT/m), each fitted with a point dipole on the samples of %4 about it: %5 fitted, %6 poor fits, %7 unresolved, %8 linear features. The analyst accepted %9 and rejected %10. Depth: of the magnetic centre below the sea surface; burial: below the seabed (the vehicle&apos;s altitude); σ: 1σ of the fit; positions in EPSG:%11.</source>
        <translation>%1 cibles pointées aux maxima du signal analytique de la grille au-dessus de %2 nT/m (bruit robuste %3 nT/m), chacune ajustée par un dipôle ponctuel sur les échantillons de %4 alentour&#xa0;: %5 ajustées, %6 mal ajustées, %7 non résolues, %8 structures linéaires. L&apos;analyste en a accepté %9 et rejeté %10. Profondeur&#xa0;: du centre magnétique sous la surface de la mer&#xa0;; enfouissement&#xa0;: sous le fond (l&apos;altitude du véhicule)&#xa0;; σ&#xa0;: 1σ de l&apos;ajustement&#xa0;; positions en EPSG:%11.</translation>
    </message>
    <message>
        <location line="+20"/>
        <location filename="../widgets/render/ReportTargetPanels.cpp" line="+56"/>
        <source>fitted</source>
        <translation>ajustée</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../widgets/render/ReportTargetPanels.cpp" line="+0"/>
        <source>poor fit</source>
        <translation>mal ajustée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>unresolved</source>
        <translation>non résolue</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>linear</source>
        <translation>linéaire</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>accepted</source>
        <translation>acceptée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rejected</source>
        <translation>rejetée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>unreviewed</source>
        <translation>non examinée</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Target list</source>
        <translation>Liste des cibles</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No target: no maximum of the analytic signal above the threshold.</source>
        <translation>Aucune cible&#xa0;: aucun maximum du signal analytique au-dessus du seuil.</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+30"/>
        <source>%1
%2</source>
        <translation>%1
%2</translation>
    </message>
    <message>
        <location line="-25"/>
        <source>Id</source>
        <translation>N°</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+28"/>
        <source>E / N (m)</source>
        <translation>E / N (m)</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>Depth (m)</source>
        <translation>Prof. (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Burial (m)</source>
        <translation>Enfouis. (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Moment (A·m²)</source>
        <translation>Moment (A·m²)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Amplitude (nT)</source>
        <translation>Amplitude (nT)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Fit RMS (nT)</source>
        <translation>RMS ajust. (nT)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>σ_h (m)</source>
        <translation>σ_h (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>σ_depth (m)</source>
        <translation>σ_prof (m)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Review</source>
        <translation>Examen</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+1"/>
        <source>Known targets</source>
        <translation>Cibles connues</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The project lists no known target.</source>
        <translation>Le projet ne liste aucune cible connue.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Each known target of the project&apos;s list is matched to the nearest target within %1 m.</source>
        <translation>Chaque cible connue de la liste du projet est associée à la cible la plus proche à moins de %1 m.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>target %1</source>
        <translation>cible %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not found: none within %1 m (nearest %2 m)</source>
        <translation>non trouvée&#xa0;: aucune à moins de %1 m (la plus proche à %2 m)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Known target</source>
        <translation>Cible connue</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Lat, lon (°)</source>
        <translation>Lat, lon (°)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Matched</source>
        <translation>Associée à</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance (m)</source>
        <translation>Distance (m)</translation>
    </message>
    <message>
        <location filename="../widgets/render/ReportTargetPanels.cpp" line="-25"/>
        <location line="+1"/>
        <source>Target panels</source>
        <translation>Fiches des cibles</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Per target: the delivered grid about it (its own colour range, 2nd to 98th percentile) with the samples fitted (grey) and the target (cross); the observed %1 along those samples (black, passes apart) and the fitted dipole&apos;s anomaly there (red).</source>
        <translation>Par cible&#xa0;: la grille livrée alentour (sa propre échelle de couleurs, du 2e au 98e centile) avec les échantillons ajustés (gris) et la cible (croix)&#xa0;; le %1 observé le long de ces échantillons (noir, passages séparés) et l&apos;anomalie du dipôle ajusté (rouge).</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>linear feature of %1 picks, %2 m long, azimuth %3°</source>
        <translation>structure linéaire de %1 pointés, longue de %2 m, azimut %3°</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>unresolved: %1 samples, no dipole fitted</source>
        <translation>non résolue&#xa0;: %1 échantillons, aucun dipôle ajusté</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: depth %2 ± %3 m, position ± %4 m, moment %5 A·m²; fit RMS %6 nT, %7 % of the variance explained on %8 samples</source>
        <translation>%1&#xa0;: profondeur %2 ± %3 m, position ± %4 m, moment %5 A·m²&#xa0;; RMS de l&apos;ajustement %6 nT, %7&#xa0;% de la variance expliquée sur %8 échantillons</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Target %1</source>
        <translation>Cible %1</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>E (m)</source>
        <translation>E (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>N (m)</source>
        <translation>N (m)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Along the samples (m)</source>
        <translation>Le long des échantillons (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Anomaly (nT)</source>
        <translation>Anomalie (nT)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>no samples</source>
        <translation>aucun échantillon</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>observed</source>
        <translation>observée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>dipole model</source>
        <translation>modèle dipolaire</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::CalibrationResultWidget</name>
    <message>
        <location filename="../widgets/calibration/CalibrationResultWidget.cpp" line="+86"/>
        <source>Parameters</source>
        <translation>Paramètres</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stability</source>
        <translation>Stabilité</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Each cell is the STD (nT) of F_cal − F_ref on the FoM of its column, calibrated with the parameters fitted on the FoM of its row. The diagonal (bold) is each FoM&apos;s own fit, about the noise; large values off the diagonal mean the FoMs disagree. Green is the lowest value, red three times it or more.</source>
        <translation>Chaque cellule donne l&apos;écart-type (nT) de F_cal − F_ref sur la FoM de sa colonne, étalonnée avec les paramètres ajustés sur la FoM de sa ligne. La diagonale (en gras) est l&apos;ajustement propre de chaque FoM, de l&apos;ordre du bruit&#xa0;; de fortes valeurs hors diagonale signifient que les FoM sont en désaccord. Le vert marque la plus faible valeur, le rouge trois fois celle-ci ou plus.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Cross-validation</source>
        <translation>Validation croisée</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Warnings</source>
        <translation>Avertissements</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>(held)</source>
        <translation>(fixé)</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>No calibration yet.</source>
        <translation>Pas encore d&apos;étalonnage.</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+206"/>
        <source>No warnings</source>
        <translation>Aucun avertissement</translation>
    </message>
    <message>
        <location line="-181"/>
        <source>Final (%1)</source>
        <translation>Final (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+64"/>
        <source>FoM %1</source>
        <translation>FoM %1</translation>
    </message>
    <message>
        <location line="-52"/>
        <source>%1 ± %2</source>
        <translation>%1 ± %2</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Not determined by this manoeuvre: held at the prior.</source>
        <translation>Non déterminé par cette manœuvre&#xa0;: maintenu à sa valeur a priori.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This FoM is flagged as inconsistent with the others.</source>
        <translation>Cette FoM est signalée comme incohérente avec les autres.</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Interval (UTC)</source>
        <translation>Intervalle (UTC)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Samples</source>
        <translation>Échantillons</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>STD raw → cal (nT)
final solution</source>
        <translation>Écart-type brut → étalonné (nT)
solution finale</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>P2P raw → cal (nT)
final solution</source>
        <translation>Crête à crête brut → étalonné (nT)
solution finale</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>STD cal (nT)
own fit</source>
        <translation>Écart-type étalonné (nT)
ajustement propre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>P2P cal (nT)
own fit</source>
        <translation>Crête à crête étalonné (nT)
ajustement propre</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Own fit</source>
        <translation>Ajustement propre</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1
%2</source>
        <translation>%1
%2</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+5"/>
        <location line="+4"/>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1; %2</source>
        <translation>%1 ; %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Final solution: %1 (strategy %2, reference %3): the fit %4; residual RMS %5 nT over %6 samples.</source>
        <translation>Solution finale : %1 (stratégie %2, référence %3) : l’ajustement %4 ; résidu RMS %5 nT sur %6 échantillons.</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>joint fit over FoMs %1</source>
        <translation>ajustement conjoint sur les FoM %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the fit of FoM %1</source>
        <translation>l&apos;ajustement de la FoM %1</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>fitted on FoM %1</source>
        <translation>ajusté sur la FoM %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on FoM %1</source>
        <translation>sur la FoM %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>FoM %1 calibrated with its own fit</source>
        <translation>FoM %1 étalonnée avec son propre ajustement</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>FoM %1 calibrated with the fit of FoM %2</source>
        <translation>FoM %1 étalonnée avec l&apos;ajustement de la FoM %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Selected FoM: %1 (lowest mean STD on the other FoMs). FoMs in the final solution: %2.</source>
        <translation>FoM retenue&#xa0;: %1 (plus faible écart-type moyen sur les autres FoM). FoM de la solution finale&#xa0;: %2.</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+21"/>
        <source>FoM %1: %2</source>
        <translation>FoM %1&#xa0;: %2</translation>
    </message>
    <message>
        <location line="-17"/>
        <source>No FoM is flagged as inconsistent.</source>
        <translation>Aucune FoM n&apos;est signalée comme incohérente.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flagged as inconsistent:</source>
        <translation>Signalées comme incohérentes&#xa0;:</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Final fit: %1</source>
        <translation>Ajustement final&#xa0;: %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Warnings (%1)</source>
        <translation>Avertissements (%1)</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::CleaningSettingsBox</name>
    <message>
        <location filename="../widgets/processing/CleaningSettingsBox.cpp" line="+21"/>
        <source>Cleaning (spikes, lag)</source>
        <translation>Nettoyage (pics, retard)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Find spikes (non-linear filter)</source>
        <translation>Chercher les pics (filtre non linéaire)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> nT</source>
        <translation> nT</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> samples</source>
        <translation> échantillons</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Interpolate across</source>
        <translation>Interpolés</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Leave out</source>
        <translation>Écartés</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>None</source>
        <translation>Aucun</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fixed</source>
        <translation>Fixé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Estimate from the lines</source>
        <translation>Estimé sur les profils</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Channel</source>
        <translation>Canal</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Threshold</source>
        <translation>Seuil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Longest spike</source>
        <translation>Pic le plus long</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Spikes are</source>
        <translation>Les pics sont</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lag</source>
        <translation>Retard</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lag (mag. late)</source>
        <translation>Retard du magnétomètre</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>No pair of opposite adjacent lines to estimate the lag from.</source>
        <translation>Aucune paire de profils voisins de sens opposés pour estimer le retard.</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Estimated lag: %1 ± %2 s (1σ, %n line pair(s))</source>
        <translation>
            <numerusform>Retard estimé&#xa0;: %1 ± %2 s (1σ, %n paire de profils)</numerusform>
            <numerusform>Retard estimé&#xa0;: %1 ± %2 s (1σ, %n paires de profils)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::ColourScale</name>
    <message>
        <location filename="../widgets/map/ColourScale.cpp" line="+93"/>
        <source>latitude</source>
        <translation>latitude</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>longitude</source>
        <translation>longitude</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>depth</source>
        <translation>profondeur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>altitude</source>
        <translation>altitude</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>heading</source>
        <translation>cap</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>pitch</source>
        <translation>tangage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll</source>
        <translation>roulis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>temperature</source>
        <translation>température</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>time</source>
        <translation>temps</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>reference field</source>
        <translation>champ de référence</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>total field (raw)</source>
        <translation>champ total (brut)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>calibrated TMI</source>
        <translation>TMI étalonné</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>filtered TMI</source>
        <translation>TMI filtré</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>anomaly</source>
        <translation>anomalie</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>anomaly before calibration</source>
        <translation>anomalie avant étalonnage</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>raw − reference</source>
        <translation>brut − référence</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>calibrated − reference</source>
        <translation>étalonné − référence</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>raw TMI</source>
        <translation>TMI brut</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::CrossoverReviewWidget</name>
    <message>
        <location filename="../widgets/crossovers/CrossoverReviewWidget.cpp" line="+8"/>
        <source>Field:</source>
        <translation>Champ&#xa0;:</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Profile</source>
        <translation>Profil</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Mean (nT)</source>
        <translation>Moyenne (nT)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>STD (nT)</source>
        <translation>Écart-type (nT)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMS (nT)</source>
        <translation>RMS (nT)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Differences seen from each profile: value on the profile − value on the other (GMT x2sys_report).</source>
        <translation>Écarts vus de chaque profil&#xa0;: valeur sur le profil − valeur sur l&apos;autre (comme GMT x2sys_report).</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Warning: %1</source>
        <translation>Avertissement&#xa0;: %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>No crossovers computed.</source>
        <translation>Aucun recoupement calculé.</translation>
    </message>
    <message numerus="yes">
        <location line="+6"/>
        <source>%n crossing(s); STD %1 nT, mean %2 nT, max |diff| %3 nT</source>
        <translation>
            <numerusform>%n recoupement&#xa0;; écart-type %1 nT, moyenne %2 nT, |écart| max %3 nT</numerusform>
            <numerusform>%n recoupements&#xa0;; écart-type %1 nT, moyenne %2 nT, |écart| max %3 nT</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>(%n left out where the field is NaN)</source>
        <translation>
            <numerusform>(%n écarté là où le champ vaut NaN)</numerusform>
            <numerusform>(%n écartés là où le champ vaut NaN)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::CrossoverTableModel</name>
    <message>
        <location filename="../widgets/crossovers/CrossoverTableModel.cpp" line="+31"/>
        <source>?</source>
        <translation>?</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>#</source>
        <translation>N°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Profile A</source>
        <translation>Profil A</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Profile B</source>
        <translation>Profil B</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time A (UTC)</source>
        <translation>Heure A (UTC)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time B (UTC)</source>
        <translation>Heure B (UTC)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Latitude (°)</source>
        <translation>Latitude (°)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Longitude (°)</source>
        <translation>Longitude (°)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Value A (nT)</source>
        <translation>Valeur A (nT)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Value B (nT)</source>
        <translation>Valeur B (nT)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A − B (nT)</source>
        <translation>A − B (nT)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>|A − B| (nT)</source>
        <translation>|A − B| (nT)</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::DiveListWidget</name>
    <message>
        <location filename="../widgets/campaign/DiveListWidget.cpp" line="+30"/>
        <source>&amp;Open Dive</source>
        <translation>&amp;Ouvrir la plongée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open the selected dive as the current project, to pick its FoMs, calibrate it and review it</source>
        <translation>Ouvrir la plongée sélectionnée comme projet courant, pour choisir ses FoM, l&apos;étalonner et la contrôler</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Run Campaign</source>
        <translation>&amp;Lancer la campagne</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Run every dive&apos;s chain on all cores, then the campaign&apos;s crossovers, levelling and mosaic, as auvmag run does</source>
        <translation>Exécuter la chaîne de chaque plongée sur tous les cœurs, puis les recoupements, le nivellement et la mosaïque de la campagne, comme auvmag run</translation>
    </message>
    <message numerus="yes">
        <location line="+44"/>
        <source>%n crossing(s)</source>
        <translation>
            <numerusform>%n recoupement</numerusform>
            <numerusform>%n recoupements</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1, STD %2 nT</source>
        <translation>%1, écart-type %2 nT</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Campaign crossovers: not merged yet.</source>
        <translation>Recoupements de la campagne&#xa0;: pas encore fusionnée.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: %2; within dives %3; between dives %4</source>
        <translation>%1&#xa0;: %2&#xa0;; dans les plongées %3&#xa0;; entre plongées %4</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Campaign crossovers, %1.</source>
        <translation>Recoupements de la campagne, %1.</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::DiveTableModel</name>
    <message>
        <location filename="../widgets/campaign/DiveTableModel.cpp" line="+63"/>
        <source>own FoMs (detected)</source>
        <translation>ses FoM (détectées)</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>own FoMs (%n)</source>
        <translation>
            <numerusform>ses FoM (%n)</numerusform>
            <numerusform>ses FoM (%n)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>from dive %1</source>
        <translation>de la plongée %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>params file %1</source>
        <translation>fichier de paramètres %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>not run</source>
        <translation>non lancée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>complete</source>
        <translation>terminée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>running</source>
        <translation>en cours</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cancelled</source>
        <translation>annulée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>failed</source>
        <translation>échouée</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 – %2 (%3 h)</source>
        <translation>%1 – %2 (%3 h)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Products in %1</source>
        <translation>Produits dans %1</translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>%1: %n crossing(s) within the dive</source>
        <translation>
            <numerusform>%1&#xa0;: %n recoupement dans la plongée</numerusform>
            <numerusform>%1&#xa0;: %n recoupements dans la plongée</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>FoM %1: STD %2 → %3 nT</source>
        <translation>FoM %1&#xa0;: écart-type %2 → %3 nT</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Dive</source>
        <translation>Plongée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Logs</source>
        <translation>Journaux</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Samples</source>
        <translation>Échantillons</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time (UTC)</source>
        <translation>Heure (UTC)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibration</source>
        <translation>Étalonnage</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FoM STD (nT)</source>
        <translation>Écart-type FoM (nT)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Crossover STD (nT)</source>
        <translation>Écart-type aux recoupements (nT)</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::FomListWidget</name>
    <message>
        <location filename="../widgets/calibration/FomListWidget.cpp" line="+52"/>
        <source>Start (UTC)</source>
        <translation>Début (UTC)</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Duration</source>
        <translation>Durée</translation>
    </message>
    <message>
        <location line="-16"/>
        <location line="+8"/>
        <source>picked</source>
        <translation>pointée</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>lasso</source>
        <translation>lasso</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>detected</source>
        <translation>détectée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>project</source>
        <translation>projet</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Footprint</source>
        <translation>Emprise</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>FoM</source>
        <translation>FoM</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Start</source>
        <translation>Début</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Headings</source>
        <translation>Caps</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Source</source>
        <translation>Origine</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ticked FoMs are used in the fit</source>
        <translation>Les FoM cochées entrent dans l&apos;ajustement</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Heading coverage</source>
        <translation>Couverture en cap</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Remove FoM</source>
        <translation>Supprimer la FoM</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Used in the fit</source>
        <translation>Utilisée dans l&apos;ajustement</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Left out of the fit</source>
        <translation>Laissée hors de l&apos;ajustement</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+4"/>
        <location line="+2"/>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <location line="-19"/>
        <source>FoM %1</source>
        <translation>FoM %1</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::FomQualityWidget</name>
    <message>
        <location filename="../widgets/calibration/FomQualityWidget.cpp" line="+32"/>
        <source>Calibration manoeuvre</source>
        <translation>Manœuvre d&apos;étalonnage</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Start (UTC):</source>
        <translation>Début (UTC)&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End (UTC):</source>
        <translation>Fin (UTC)&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Duration:</source>
        <translation>Durée&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples:</source>
        <translation>Échantillons&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Footprint:</source>
        <translation>Emprise&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Extents:</source>
        <translation>Étendue&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Depth:</source>
        <translation>Immersion&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pitch:</source>
        <translation>Tangage&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll:</source>
        <translation>Roulis&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IGRF range over footprint:</source>
        <translation>Variation de l&apos;IGRF sur l&apos;emprise&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IGRF horizontal gradient:</source>
        <translation>Gradient horizontal de l&apos;IGRF&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Heading from:</source>
        <translation>Source du cap&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Heading coverage:</source>
        <translation>Couverture en cap&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Field directions (sphere):</source>
        <translation>Directions du champ (sphère)&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max angle from mean:</source>
        <translation>Angle max. à la moyenne&#xa0;:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Headings</source>
        <translation>Caps</translation>
    </message>
    <message>
        <location line="+46"/>
        <location line="+7"/>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>not in the log</source>
        <translation>absent du journal</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 … %2 %3</source>
        <translation>%1 … %2 %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 s (%2)</source>
        <translation>%1 s (%2)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 m (diagonal)</source>
        <translation>%1 m (diagonale)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 m east × %2 m north</source>
        <translation>%1 m est × %2 m nord</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no position in the log</source>
        <translation>aucune position dans le journal</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 nT</source>
        <translation>%1 nT</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 nT/m</source>
        <translation>%1 nT/m</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>heading column</source>
        <translation>colonne de cap</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>horizontal field direction (no heading column)</source>
        <translation>direction du champ horizontal (pas de colonne de cap)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1° of 360°</source>
        <translation>%1° sur 360°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 % of the cells</source>
        <translation>%1 % des cellules</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::HeadingRoseWidget</name>
    <message>
        <location filename="../widgets/calibration/HeadingRoseWidget.cpp" line="+41"/>
        <source>no heading data</source>
        <translation>aucune donnée de cap</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1° of 360°</source>
        <translation>%1° sur 360°</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>E</source>
        <translation>E</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>W</source>
        <translation>O</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Heading coverage: %1</source>
        <translation>Couverture en cap&#xa0;: %1</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::Job</name>
    <message>
        <location filename="../widgets/jobs/Job.cpp" line="+90"/>
        <source>unknown error</source>
        <translation>erreur inconnue</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::LevellingSettingsBox</name>
    <message>
        <location filename="../widgets/processing/LevellingSettingsBox.cpp" line="+22"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Levelling</source>
        <translation>Nivellement</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Off</source>
        <translation>Désactivé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Constant per profile</source>
        <translation>Constante par profil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drift per profile</source>
        <translation>Dérive par profil</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>mean (offsets sum to 0)</source>
        <translation>moyenne (somme des décalages nulle)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Micro-levelling of the grid</source>
        <translation>Micro-nivellement de la grille</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Tie-line levelling</source>
        <translation>Nivellement par lignes de contrôle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Held fixed</source>
        <translation>Maintenu fixe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cutoffs across, along</source>
        <translation>Coupures : travers, long</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::LogSummaryWidget</name>
    <message>
        <location filename="../widgets/summary/LogSummaryWidget.cpp" line="+37"/>
        <source>Dive log</source>
        <translation>Journal de plongée</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Files:</source>
        <translation>Fichiers&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples:</source>
        <translation>Échantillons&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rate:</source>
        <translation>Cadence&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start (UTC):</source>
        <translation>Début (UTC)&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End (UTC):</source>
        <translation>Fin (UTC)&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Duration:</source>
        <translation>Durée&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Columns:</source>
        <translation>Colonnes&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time gaps:</source>
        <translation>Lacunes temporelles&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Latitude:</source>
        <translation>Latitude&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Longitude:</source>
        <translation>Longitude&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Depth:</source>
        <translation>Immersion&#xa0;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rows skipped:</source>
        <translation>Lignes ignorées&#xa0;:</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+39"/>
        <source>Warnings</source>
        <translation>Avertissements</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>none</source>
        <translation>aucune</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n gap(s), %1 s in total</source>
        <translation>
            <numerusform>%n lacune, %1 s au total</numerusform>
            <numerusform>%n lacunes, %1 s au total</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+1"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Warnings: none</source>
        <translation>Avertissements&#xa0;: aucun</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warnings (%1)</source>
        <translation>Avertissements (%1)</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::MapLayerPanel</name>
    <message>
        <location filename="../widgets/map/MapLayerPanel.cpp" line="+15"/>
        <source>Layer</source>
        <translation>Couche</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Opacity</source>
        <translation>Opacité</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Size</source>
        <translation>Taille</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Track</source>
        <translation>Trace</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Grid</source>
        <translation>Grille</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Crossovers</source>
        <translation>Recoupements</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Targets</source>
        <translation>Cibles</translation>
    </message>
    <message>
        <location line="+10"/>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Hill-shade</source>
        <translation>Ombrage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shade the grid as relief lit from the north-west</source>
        <translation>Ombrer la grille comme un relief éclairé du nord-ouest</translation>
    </message>
    <message>
        <location line="+7"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Line width or marker size on screen, at any zoom</source>
        <translation>Épaisseur de ligne ou taille des symboles à l’écran, à tout zoom</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::MapLegend</name>
    <message numerus="yes">
        <location filename="../widgets/map/MapLegend.cpp" line="+148"/>
        <source>… %n more</source>
        <translation>
            <numerusform>… %n de plus</numerusform>
            <numerusform>… %n de plus</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::MaskListWidget</name>
    <message>
        <location filename="../widgets/processing/MaskListWidget.cpp" line="+24"/>
        <source>Time</source>
        <translation>Temps</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Area</source>
        <translation>Zone</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Range</source>
        <translation>Plage</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Masked samples stay in processed.csv, flagged and left out of the anomaly. Drag on the time series or lasso on the map to mask.</source>
        <translation>Les échantillons masqués restent dans processed.csv, marqués et écartés de l’anomalie. Glissez sur les séries temporelles ou tracez un lasso sur la carte pour masquer.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Mask time</source>
        <translation>Masquer un intervalle</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Drag on the time series to mask an interval</source>
        <translation>Glissez sur les séries temporelles pour masquer un intervalle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mask area</source>
        <translation>Masquer une zone</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Draw round an area of the map to mask the track in it</source>
        <translation>Entourez une zone de la carte pour en masquer la trajectoire</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mask range…</source>
        <translation>Masquer une plage…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Remove</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Where</source>
        <translation>Où</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Reason</source>
        <translation>Motif</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Samples</source>
        <translation>Échantillons</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>%1–%2 (%3 s)</source>
        <translation>%1–%2 (%3 s)</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n vertices</source>
        <translation>
            <numerusform>%n sommet</numerusform>
            <numerusform>%n sommets</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 %2 … %3</source>
        <translation>%1 %2 … %3</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::ParameterStabilityChart</name>
    <message>
        <location filename="../widgets/calibration/ParameterStabilityChart.cpp" line="+113"/>
        <source>No calibration result</source>
        <translation>Aucun résultat d&apos;étalonnage</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>FoM fit ± 1σ</source>
        <translation>Ajustement de la FoM ± 1σ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>flagged FoM</source>
        <translation>FoM signalée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>held (not determined)</source>
        <translation>fixé (non déterminé)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>final solution (%1)</source>
        <translation>solution finale (%1)</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::ProcessOptionsWidget</name>
    <message>
        <location filename="../widgets/processing/ProcessOptionsWidget.cpp" line="+35"/>
        <source>Low-pass filter (Butterworth, zero phase)</source>
        <translation>Filtre passe-bas (Butterworth, phase nulle)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Live preview on the visible range</source>
        <translation>Aperçu en direct sur l&apos;intervalle visible</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cutoff</source>
        <translation>Fréquence de coupure</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Order</source>
        <translation>Ordre</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Profiles</source>
        <translation>Profils</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Find the profiles from the track (ignore the log&apos;s line column)</source>
        <translation>Profils d&apos;après la trajectoire (sans la colonne line)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+19"/>
        <location line="+5"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location line="-23"/>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Only runs along the survey&apos;s two axes</source>
        <translation>Seulement les segments le long des deux axes du levé</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Shortest profile</source>
        <translation>Profil le plus court</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Course spread</source>
        <translation>Dispersion de la route</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Grid</source>
        <translation>Grille</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Natural neighbour (Sibson)</source>
        <translation>Voisins naturels (Sibson)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Linear (Delaunay)</source>
        <translation>Linéaire (Delaunay)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>3 × cell</source>
        <translation>3 × maille</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Field</source>
        <translation>Champ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cell size</source>
        <translation>Taille de maille</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Method</source>
        <translation>Méthode</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No data beyond</source>
        <translation>Pas de données au-delà de</translation>
    </message>
    <message>
        <location line="+121"/>
        <source>The cutoff must be below the Nyquist frequency (%1 Hz).</source>
        <translation>La fréquence de coupure doit être inférieure à la fréquence de Nyquist (%1 Hz).</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Gain (zero phase): %1 at 0.1 Hz, %2 at the cutoff, %3 at 1 Hz; sampled at %4 Hz.</source>
        <translation>Gain (phase nulle)&#xa0;: %1 à 0,1 Hz, %2 à la coupure, %3 à 1 Hz&#xa0;; échantillonnage à %4 Hz.</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::RangeMaskDialog</name>
    <message>
        <location filename="../widgets/processing/RangeMaskDialog.cpp" line="+30"/>
        <source>Mask a value range</source>
        <translation>Masquer une plage de valeurs</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no lower bound</source>
        <translation>sans borne inférieure</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Channel</source>
        <translation>Canal</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>From</source>
        <translation>De</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>To</source>
        <translation>À</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reason</source>
        <translation>Motif</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::TargetProfilePlot</name>
    <message>
        <location filename="../widgets/targets/TargetProfilePlot.cpp" line="+37"/>
        <source>Select a target to see its anomaly along its lines</source>
        <translation>Sélectionnez une cible pour voir son anomalie le long de ses lignes</translation>
    </message>
    <message>
        <location line="+90"/>
        <source>nT</source>
        <translation>nT</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>distance along the line (m)</source>
        <translation>distance le long de la ligne (m)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>off-line</source>
        <translation>hors ligne</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>observed</source>
        <translation>observé</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>dipole</source>
        <translation>dipôle</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::TargetReviewWidget</name>
    <message>
        <location filename="../widgets/targets/TargetReviewWidget.cpp" line="+36"/>
        <source>Detect Targets</source>
        <translation>Détecter les cibles</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pick the analytic signal&apos;s maxima on the grid and fit a dipole to each (grids first when there is no grid)</source>
        <translation>Pointer les maxima du signal analytique sur la grille et ajuster un dipôle à chacun (maille d&apos;abord s&apos;il n&apos;y a pas de grille)</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Accept</source>
        <translation>&amp;Accepter</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Accept the selected target: a real object</source>
        <translation>Accepter la cible sélectionnée : un objet réel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Reject</source>
        <translation>&amp;Rejeter</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Reject the selected target: not an object</source>
        <translation>Rejeter la cible sélectionnée : pas un objet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Unreviewed</source>
        <translation>&amp;Non examinée</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Take back the verdict on the selected target</source>
        <translation>Retirer le verdict sur la cible sélectionnée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Comment…</source>
        <translation>&amp;Commenter…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Write a comment on the selected target</source>
        <translation>Écrire un commentaire sur la cible sélectionnée</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Comment on Target %1</source>
        <translation>Commentaire sur la cible %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Comment:</source>
        <translation>Commentaire :</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>No targets detected yet: process the survey, then Detect Targets.</source>
        <translation>Aucune cible détectée : traitez le levé, puis Détecter les cibles.</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::TargetSettingsBox</name>
    <message>
        <location filename="../widgets/targets/TargetSettingsBox.cpp" line="+25"/>
        <source>Detection</source>
        <translation>Détection</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> nT/m</source>
        <translation> nT/m</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Analytic-signal level a pick must exceed; auto (0): the noise factor × the map&apos;s robust noise</source>
        <translation>Niveau du signal analytique qu&apos;un pointé doit dépasser ; auto (0) : le facteur de bruit × le bruit robuste de la carte</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Threshold:</source>
        <translation>Seuil :</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>With an auto threshold: the threshold as a multiple of the analytic signal&apos;s robust noise (1.4826 × MAD)</source>
        <translation>Avec un seuil auto : le seuil en multiple du bruit robuste du signal analytique (1,4826 × MAD)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Noise factor:</source>
        <translation>Facteur de bruit :</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+3"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Two picks closer than this are one target</source>
        <translation>Deux pointés plus proches que cela sont une seule cible</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min. separation:</source>
        <translation>Séparation min. :</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Along-track samples within this distance of a pick are fitted</source>
        <translation>Les échantillons le long de la trace à moins de cette distance d&apos;un pointé sont ajustés</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample radius:</source>
        <translation>Rayon des échantillons :</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Euler depth (SI 3)</source>
        <translation>Profondeur d&apos;Euler (IS 3)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A second depth estimate by Euler deconvolution of the grid</source>
        <translation>Une seconde estimation de la profondeur par déconvolution d&apos;Euler de la grille</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::TargetTableModel</name>
    <message>
        <location filename="../widgets/targets/TargetTableModel.cpp" line="+41"/>
        <source>accepted</source>
        <translation>acceptée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>rejected</source>
        <translation>rejetée</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>unreviewed</source>
        <translation>non examinée</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>fitted</source>
        <translation>ajustée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>poor fit</source>
        <translation>ajustement médiocre</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>linear</source>
        <translation>linéaire</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>unresolved</source>
        <translation>non résolue</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>linear, %1 m</source>
        <translation>linéaire, %1 m</translation>
    </message>
    <message numerus="yes">
        <location line="+78"/>
        <source>%n pick(s) along a trace of %1 m, azimuth %2°</source>
        <translation>
            <numerusform>%n pointé le long d&apos;une trace de %1 m, azimut %2°</numerusform>
            <numerusform>%n pointés le long d&apos;une trace de %1 m, azimut %2°</numerusform>
        </translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Depth of the magnetic centre below the sea surface</source>
        <translation>Profondeur du centre magnétique sous la surface de la mer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Depth below the seabed, from the vehicle&apos;s altitude</source>
        <translation>Profondeur sous le fond, d&apos;après l&apos;altitude du véhicule</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Peak-to-peak of the observed anomaly on the target&apos;s samples</source>
        <translation>Crête à crête de l&apos;anomalie observée sur les échantillons de la cible</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>1σ of the horizontal position</source>
        <translation>1σ de la position horizontale</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>1σ of the depth</source>
        <translation>1σ de la profondeur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Distance to the matched known target</source>
        <translation>Distance à la cible connue appariée</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>#</source>
        <translation>n°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Review</source>
        <translation>Examen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Depth (m)</source>
        <translation>Profondeur (m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Burial (m)</source>
        <translation>Enfouissement (m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Moment (A·m²)</source>
        <translation>Moment (A·m²)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Amplitude (nT)</source>
        <translation>Amplitude (nT)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fit RMS (nT)</source>
        <translation>RMS de l&apos;ajustement (nT)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>σ_h (m)</source>
        <translation>σ_h (m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>σ_depth (m)</source>
        <translation>σ_prof (m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Known target</source>
        <translation>Cible connue</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Distance (m)</source>
        <translation>Distance (m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Comment</source>
        <translation>Commentaire</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::TimeSeriesView</name>
    <message>
        <location filename="../widgets/plots/TimeSeriesViewChannels.cpp" line="+61"/>
        <source>Hide “%1”</source>
        <translation>Masquer « %1 »</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Panels</source>
        <translation>Panneaux</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Add a channel of the log</source>
        <translation>Ajouter un canal du journal</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../widgets/plots/TimeSeriesViewLayout.cpp" line="+178"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Reset view</source>
        <translation>Réinitialiser la vue</translation>
    </message>
    <message>
        <location filename="../widgets/plots/TimeSeriesViewLayout.cpp" line="-13"/>
        <source>No values in this time range</source>
        <translation>Aucune valeur dans cet intervalle de temps</translation>
    </message>
    <message>
        <location line="+97"/>
        <source>UTC %1</source>
        <translation>UTC %1</translation>
    </message>
    <message>
        <location filename="../widgets/plots/TimeSeriesView.cpp" line="+48"/>
        <source>Channels</source>
        <translation>Canaux</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show or hide panels, or add a panel for any channel of the log</source>
        <translation>Afficher ou masquer des panneaux, ou ajouter un panneau pour n’importe quel canal du journal</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::TrackMapView</name>
    <message>
        <location filename="../widgets/map/TrackMapOverlays.cpp" line="+27"/>
        <source>%1 km</source>
        <translation>%1 km</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <location line="+81"/>
        <location filename="../widgets/map/TrackMapView.cpp" line="+305"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Open a dive log (File ▸ Open…) or drop CSV files here</source>
        <translation>Ouvrez un journal de plongée (Fichier ▸ Ouvrir…) ou déposez ici des fichiers CSV</translation>
    </message>
    <message>
        <location filename="../widgets/map/TrackMapScene.cpp" line="+344"/>
        <source>This log has no positions (lat, lon): no track to show</source>
        <translation>Ce journal n&apos;a pas de positions (lat, lon)&#xa0;: aucune trajectoire à afficher</translation>
    </message>
    <message>
        <location filename="../widgets/map/TrackMapView.cpp" line="-8"/>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1  |  UTM %2%3 %4 E %5 N</source>
        <translation>%1  |  UTM %2%3 %4 E %5 N</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <location filename="../widgets/map/TrackMapLayers.cpp" line="+24"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: %2</source>
        <translation>%1&#xa0;: %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: %2 (%3)</source>
        <translation>%1&#xa0;: %2 (%3)</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Track</source>
        <translation>Trace</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Dives</source>
        <translation>Plongées</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Grid</source>
        <translation>Grille</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Crossovers</source>
        <translation>Recoupements</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>difference</source>
        <translation>écart</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>nT</source>
        <translation>nT</translation>
    </message>
    <message>
        <location line="+119"/>
        <source>grid %1</source>
        <translation>grille %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>track %1 %2</source>
        <translation>trace %1 %2</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::TrackView3D</name>
    <message>
        <location filename="../widgets/map/TrackView3D.cpp" line="+184"/>
        <source>east (m)</source>
        <translation>est (m)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>north (m)</source>
        <translation>nord (m)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>height (m)</source>
        <translation>hauteur (m)</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Open a dive log with positions and depth to see it in 3D</source>
        <translation>Ouvrez un journal de plongée avec positions et immersion pour le voir en 3D</translation>
    </message>
    <message>
        <location line="+89"/>
        <source>Track: %1 (%2)</source>
        <translation>Trace&#xa0;: %1 (%2)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>m</source>
        <translation>m</translation>
    </message>
</context>
<context>
    <name>auvmag::widgets::VtkOpenGLWidget</name>
    <message>
        <location filename="../widgets/vtk/VtkOpenGLWidget.cpp" line="+64"/>
        <source>the &quot;%1&quot; display platform cannot show OpenGL widgets</source>
        <translation>la plateforme d&apos;affichage « %1 » ne peut pas afficher de widgets OpenGL</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>no OpenGL context can be created on the &quot;%1&quot; display platform</source>
        <translation>aucun contexte OpenGL ne peut être créé sur la plateforme d&apos;affichage « %1 »</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the OpenGL context of the &quot;%1&quot; display platform cannot be used</source>
        <translation>le contexte OpenGL de la plateforme d&apos;affichage « %1 » est inutilisable</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the display offers OpenGL %1.%2 only</source>
        <translation>l&apos;affichage n&apos;offre que OpenGL %1.%2</translation>
    </message>
</context>
<context>
    <name>auvmag::workstation</name>
    <message>
        <location filename="../app/workstation/SessionRestore.cpp" line="+36"/>
        <source>calibration</source>
        <translation>étalonnage</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>processing</source>
        <translation>traitement</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>crossovers</source>
        <translation>croisements</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>grid</source>
        <translation>grille</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>targets</source>
        <translation>cibles</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>fit again</source>
        <translation>ajuster à nouveau</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>process again</source>
        <translation>traiter à nouveau</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>grid again</source>
        <translation>mailler à nouveau</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>detect again</source>
        <translation>détecter à nouveau</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>no %1 recorded: %2</source>
        <translation>aucun %1 enregistré&#xa0;: %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 is missing: %2</source>
        <translation>%1 est absent&#xa0;: %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the dive log changed since %1: %2</source>
        <translation>le journal de plongée a changé depuis %1&#xa0;: %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 settings changed since %2: %3</source>
        <translation>réglages «&#xa0;%1&#xa0;» modifiés depuis %2&#xa0;: %3</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 was made from a stale %2: %3</source>
        <translation>%1 a été produit avec un %2 périmé&#xa0;: %3</translation>
    </message>
    <message>
        <location line="+107"/>
        <source>Nothing reloaded from %1</source>
        <translation>Rien rechargé depuis %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reloaded from %1: %2</source>
        <translation>Rechargé depuis %1&#xa0;: %2</translation>
    </message>
</context>
<context>
    <name>auvmag::workstation::MainWindow</name>
    <message>
        <location filename="../app/workstation/MainWindow.cpp" line="+32"/>
        <location filename="../app/workstation/MainWindowDisplay.cpp" line="+309"/>
        <source>auvmag workstation[*]</source>
        <translation>Station de travail auvmag[*]</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the running job</source>
        <translation>Arrêter la tâche en cours</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cancelling…</source>
        <translation>Annulation…</translation>
    </message>
    <message>
        <location line="-36"/>
        <source>Ready: open a dive log (File ▸ Open) or a project</source>
        <translation>Prêt&#xa0;: ouvrez un journal de plongée (Fichier ▸ Ouvrir) ou un projet</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowViews.cpp" line="+77"/>
        <source>Raw (|H| before calibration)</source>
        <translation>Brut (|H| avant étalonnage)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrated</source>
        <translation>Étalonné</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Map</source>
        <translation>Carte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Raw | Calibrated</source>
        <translation>Brut | Étalonné</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>3D</source>
        <translation>3D</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Drag on the time axis, lasso on the map, or detect, to add a FoM.</source>
        <translation>Glissez sur l&apos;axe des temps, tracez un lasso sur la carte ou lancez la détection pour ajouter une FoM.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Joint fit of the FoMs used</source>
        <translation>Ajustement conjoint des FoM utilisées</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Best single FoM</source>
        <translation>Meilleure FoM seule</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Solution:</source>
        <translation>Solution&#xa0;:</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Calibration manoeuvres</source>
        <translation>Manœuvres d&apos;étalonnage</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Calibration</source>
        <translation>Étalonnage</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Processing</source>
        <translation>Traitement</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Crossovers</source>
        <translation>Recoupements</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Summary</source>
        <translation>Résumé</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Map layers</source>
        <translation>Couches de la carte</translation>
    </message>
    <message>
        <location line="+71"/>
        <source>%1  |  %2</source>
        <translation>%1  |  %2</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowActions.cpp" line="+63"/>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open Dive Log…</source>
        <translation>&amp;Ouvrir un journal de plongée…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open one or more CSV files of a dive log</source>
        <translation>Ouvrir un ou plusieurs fichiers CSV d&apos;un journal de plongée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open with &amp;Format File…</source>
        <translation>Ouvrir avec un &amp;fichier de format…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open CSV files in another layout, described by a format file</source>
        <translation>Ouvrir des fichiers CSV d&apos;une autre structure, décrite par un fichier de format</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open &amp;Project…</source>
        <translation>Ouvrir un &amp;projet…</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../app/workstation/MainWindowProject.cpp" line="+57"/>
        <source>Open Project</source>
        <translation>Ouvrir un projet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Projects (*.json);;All files (*)</source>
        <translation>Projets (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Open &amp;Recent</source>
        <translation>Ouvrir un fichier &amp;récent</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Save Project</source>
        <translation>&amp;Enregistrer le projet</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+8"/>
        <location filename="../app/workstation/MainWindowProject.cpp" line="+13"/>
        <location line="+19"/>
        <source>Save Project</source>
        <translation>Enregistrer le projet</translation>
    </message>
    <message>
        <location line="-6"/>
        <location line="+6"/>
        <location filename="../app/workstation/MainWindowProject.cpp" line="+0"/>
        <source>Projects (*.json)</source>
        <translation>Projets (*.json)</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Save Project &amp;As…</source>
        <translation>Enregistrer le projet &amp;sous…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Load &amp;Targets…</source>
        <translation>Charger des &amp;cibles…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Known Targets (name, lat, lon)</source>
        <translation>Cibles connues (nom, lat, lon)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>Fichiers CSV (*.csv);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&amp;Export</source>
        <translation>E&amp;xporter</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Grid as &amp;GeoTIFF…</source>
        <translation>Grille en &amp;GeoTIFF…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>GeoTIFF (*.tif)</source>
        <translation>GeoTIFF (*.tif)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Survey as Geo&amp;Package…</source>
        <translation>Levé en Geo&amp;Package…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>GeoPackage (*.gpkg)</source>
        <translation>GeoPackage (*.gpkg)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Processed CSV…</source>
        <translation>CSV &amp;traité…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Calibration &amp;params.json…</source>
        <translation>Étalonnage en params.&amp;json…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Client QA &amp;Report (PDF)…</source>
        <translation>&amp;Rapport qualité client (PDF)…</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../app/workstation/MainWindowExports.cpp" line="+68"/>
        <location line="+11"/>
        <source>Client QA Report</source>
        <translation>Rapport qualité client</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Runs the saved project&apos;s whole chain, as auvmag report does, and writes the PDF</source>
        <translation>Exécute toute la chaîne du projet enregistré, comme auvmag report, et écrit le PDF</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Image of the View…</source>
        <translation>&amp;Image de la vue…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Image of the View</source>
        <translation>Image de la vue</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PNG (*.png)</source>
        <translation>PNG (*.png)</translation>
    </message>
    <message>
        <location line="-48"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location line="-29"/>
        <source>Open &amp;Campaign…</source>
        <translation>Ouvrir une &amp;campagne…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open a campaign.json: its dives, their calibration and all their tracks</source>
        <translation>Ouvrir un campaign.json&#xa0;: ses plongées, leur étalonnage et toutes leurs traces</translation>
    </message>
    <message>
        <location line="+85"/>
        <source>&amp;Edit</source>
        <translation>&amp;Édition</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Survey</source>
        <translation>&amp;Levé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Detect FoMs</source>
        <translation>&amp;Détecter les FoM</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Find the calibration manoeuvres in the dive</source>
        <translation>Rechercher les manœuvres d&apos;étalonnage dans la plongée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Lasso FoM on the Map</source>
        <translation>FoM au &amp;lasso sur la carte</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Draw round a manoeuvre on the map to add it as a FoM</source>
        <translation>Entourer une manœuvre sur la carte pour l&apos;ajouter comme FoM</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Fit Calibration</source>
        <translation>&amp;Ajuster l&apos;étalonnage</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Process Survey</source>
        <translation>&amp;Traiter le levé</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Grid</source>
        <translation>&amp;Grille</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Detect &amp;Targets</source>
        <translation>Détecter les &amp;cibles</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pick the targets on the grid&apos;s analytic signal and fit a dipole to each</source>
        <translation>Pointer les cibles sur le signal analytique de la grille et ajuster un dipôle à chacune</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Fit All Views</source>
        <translation>&amp;Recadrer toutes les vues</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;System Language</source>
        <translation>Langue du &amp;système</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+4"/>
        <source>The language changes at the next start of the workstation</source>
        <translation>La langue change au prochain démarrage de la station de travail</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Applies at the next start</source>
        <translation>S&apos;applique au prochain démarrage</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About auvmag workstation</source>
        <translation>À &amp;propos de la station de travail auvmag</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About auvmag workstation</source>
        <translation>À propos de la station de travail auvmag</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;auvmag workstation&lt;/b&gt; %1&lt;br&gt;AUV magnetometer calibration and magnetic anomaly mapping.&lt;br&gt;&lt;br&gt;Time series: drag pans, the wheel zooms, drag on the time axis adds a FoM. Map: drag pans, the wheel zooms, &apos;r&apos; or Home fits.</source>
        <translation>&lt;b&gt;Station de travail auvmag&lt;/b&gt; %1&lt;br&gt;Étalonnage des magnétomètres d&apos;AUV et cartographie des anomalies magnétiques.&lt;br&gt;&lt;br&gt;Séries temporelles&#xa0;: un glisser déplace, la molette zoome, un glisser sur l&apos;axe des temps ajoute une FoM. Carte&#xa0;: un glisser déplace, la molette zoome, «&#xa0;r&#xa0;» ou Origine recadre.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Main</source>
        <translation>Principale</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Open</source>
        <translation>Ouvrir</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Save</source>
        <translation>Enregistrer</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Undo</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Redo</source>
        <translation>Rétablir</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Detect</source>
        <translation>Détecter</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Lasso</source>
        <translation>Lasso</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit</source>
        <translation>Ajuster</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Process</source>
        <translation>Traiter</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Grid</source>
        <translation>Grille</translation>
    </message>
    <message>
        <location line="+10"/>
        <source> Colour by: </source>
        <translation> Couleur selon&#xa0;: </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Channel that colours the track</source>
        <translation>Voie qui colore la trajectoire</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> Saturate: </source>
        <translation> Saturer&#xa0;: </translation>
    </message>
    <message>
        <location line="+6"/>
        <source> % each end</source>
        <translation> % à chaque extrémité</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Share of the values clipped at each end of the colour scales</source>
        <translation>Part des valeurs écrêtées à chaque extrémité des échelles de couleur</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>linear</source>
        <translation>linéaire</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>equalised</source>
        <translation>égalisé</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Linear colour scale, or histogram-equalised: each colour covers as many values</source>
        <translation>Échelle de couleurs linéaire, ou égalisée par histogramme&#xa0;: chaque couleur couvre autant de valeurs</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowJobs.cpp" line="+56"/>
        <source>%1 failed</source>
        <translation>Échec&#xa0;: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 failed.</source>
        <translation>Échec&#xa0;: %1.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 cancelled</source>
        <translation>Annulé&#xa0;: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1…</source>
        <translation>%1…</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowProject.cpp" line="-57"/>
        <source>Open Dive Log</source>
        <translation>Ouvrir un journal de plongée</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>CSV files (*.csv *.txt);;All files (*)</source>
        <translation>Fichiers CSV (*.csv *.txt);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Open Format File</source>
        <translation>Ouvrir un fichier de format</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Format files (*.json);;All files (*)</source>
        <translation>Fichiers de format (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>(unreadable)</source>
        <translation>(illisible)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the unsaved dive %1</source>
        <translation>la plongée non enregistrée %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The last session ended unexpectedly. Its unsaved work on %1 was autosaved at %2. Recover it?</source>
        <translation>La dernière session s&apos;est terminée de façon inattendue. Son travail non enregistré sur %1 a été sauvegardé automatiquement le %2. Le récupérer&#xa0;?</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>The products in %1 are not reloaded: %2</source>
        <translation>Les produits de %1 ne sont pas rechargés&#xa0;: %2</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Reloading the products</source>
        <translation>Rechargement des produits</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowExports.cpp" line="-11"/>
        <location filename="../app/workstation/MainWindowProject.cpp" line="-117"/>
        <source>The project could not be read.</source>
        <translation>Le projet n&apos;a pas pu être lu.</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowJobs.cpp" line="+23"/>
        <source>Loading %1</source>
        <translation>Chargement de %1</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>Loaded %1</source>
        <translation>Chargé&#xa0;: %1</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Loaded %1 with %n warning(s)</source>
        <translation>
            <numerusform>Chargé&#xa0;: %1, avec %n avertissement</numerusform>
            <numerusform>Chargé&#xa0;: %1, avec %n avertissements</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowProject.cpp" line="+13"/>
        <source>The project could not be saved.</source>
        <translation>Le projet n&apos;a pas pu être enregistré.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Saved %1</source>
        <translation>Enregistré&#xa0;: %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Unsaved Changes</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The project has unsaved changes. Save them first?</source>
        <translation>Le projet comporte des modifications non enregistrées. Les enregistrer d&apos;abord&#xa0;?</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindow.cpp" line="+4"/>
        <source>Autosave failed: %1</source>
        <translation>Échec de l&apos;enregistrement automatique&#xa0;: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/workstation/MainWindowProject.cpp" line="+116"/>
        <source>%n target(s) from %1</source>
        <translation>
            <numerusform>%n cible depuis %1</numerusform>
            <numerusform>%n cibles depuis %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Load Targets</source>
        <translation>Charger des cibles</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The targets could not be read.</source>
        <translation>Les cibles n&apos;ont pas pu être lues.</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowJobs.cpp" line="+15"/>
        <source>Detecting FoMs</source>
        <translation>Détection des FoM</translation>
    </message>
    <message numerus="yes">
        <location line="+14"/>
        <source>%n FoM candidate(s) found</source>
        <translation>
            <numerusform>%n FoM candidate trouvée</numerusform>
            <numerusform>%n FoM candidates trouvées</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>; %n overlapping a listed FoM left out</source>
        <translation>
            <numerusform>; %n chevauchant une FoM de la liste laissée de côté</numerusform>
            <numerusform>; %n chevauchant une FoM de la liste laissées de côté</numerusform>
        </translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Tick at least one FoM to fit</source>
        <translation>Cochez au moins une FoM à ajuster</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Fitting the calibration</source>
        <translation>Ajustement de l&apos;étalonnage</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Calibrated (quality %1): STD of F − reference on FoM %2 %3 → %4 nT</source>
        <translation>Calibré (qualité %1) : écart-type de F − référence sur la FoM %2 %3 → %4 nT</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Fit the calibration first</source>
        <translation>Ajustez d&apos;abord l&apos;étalonnage</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Processing the survey</source>
        <translation>Traitement du levé</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Processed: %1 profiles</source>
        <translation>Traité&#xa0;: %1 profils</translation>
    </message>
    <message>
        <location line="+8"/>
        <location filename="../app/workstation/MainWindowTargets.cpp" line="+75"/>
        <source>Process the survey first</source>
        <translation>Traitez d&apos;abord le levé</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Gridding %1</source>
        <translation>Maillage de %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Grid: %1 × %2 cells of %3 m, EPSG:%4</source>
        <translation>Grille&#xa0;: %1 × %2 mailles de %3 m, EPSG:%4</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowExports.cpp" line="-35"/>
        <source>Export GeoTIFF</source>
        <translation>Exporter en GeoTIFF</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The GeoTIFF could not be written.</source>
        <translation>Le GeoTIFF n&apos;a pas pu être écrit.</translation>
    </message>
    <message>
        <location line="-6"/>
        <location line="+90"/>
        <source>Wrote %1</source>
        <translation>Écrit&#xa0;: %1</translation>
    </message>
    <message>
        <location line="-78"/>
        <source>Export GeoPackage</source>
        <translation>Exporter en GeoPackage</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The GeoPackage could not be written.</source>
        <translation>Le GeoPackage n&apos;a pas pu être écrit.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Export Processed CSV</source>
        <translation>Exporter le CSV traité</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The CSV could not be written.</source>
        <translation>Le CSV n&apos;a pas pu être écrit.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Export params.json</source>
        <translation>Exporter params.json</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The calibration could not be written.</source>
        <translation>L&apos;étalonnage n&apos;a pas pu être écrit.</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Wrote %1 and, running the chain, %2 in %3</source>
        <translation>Écrit&#xa0;: %1 et, par la chaîne de traitement, %2 dans %3</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Export Image</source>
        <translation>Exporter l&apos;image</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The image could not be written.</source>
        <translation>L&apos;image n&apos;a pas pu être écrite.</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowDisplay.cpp" line="-240"/>
        <source>IGRF-14</source>
        <translation>IGRF-14</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>f_ref</source>
        <translation>f_ref</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>F − ref.</source>
        <translation>F − réf.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>raw − %1</source>
        <translation>brut − %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Attitude</source>
        <translation>Attitude</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowCleaning.cpp" line="+108"/>
        <source>Cleaning</source>
        <translation>Nettoyage</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Time mask added (%1 s): type its reason in the Cleaning list; Ctrl+Z undoes</source>
        <translation>Masque temporel ajouté (%1 s)&#xa0;: saisissez son motif dans la liste Nettoyage&#xa0;; Ctrl+Z pour annuler</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>An area mask needs at least three corners: not added</source>
        <translation>Un masque de zone demande au moins trois sommets&#xa0;: non ajouté</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Area mask added: type its reason in the Cleaning list</source>
        <translation>Masque de zone ajouté&#xa0;: saisissez son motif dans la liste Nettoyage</translation>
    </message>
    <message>
        <location line="+118"/>
        <source>Spikes: %1 flagged, %2 kept, %3 marked by the analyst. Click a ring on the Cleaning panel to keep a spike or flag it again; Ctrl+click the trace to mark one.</source>
        <translation>Pics&#xa0;: %1 marqués, %2 conservés, %3 ajoutés par l’analyste. Cliquez un cercle du panneau Nettoyage pour conserver un pic ou le marquer de nouveau&#xa0;; Ctrl+clic sur la courbe pour en ajouter un.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Spikes show after processing.</source>
        <translation>Les pics s’affichent après le traitement.</translation>
    </message>
    <message>
        <location line="+16"/>
        <location filename="../app/workstation/MainWindowDisplay.cpp" line="-17"/>
        <location line="+6"/>
        <location line="+83"/>
        <location line="+61"/>
        <location line="+8"/>
        <location line="+34"/>
        <location line="+3"/>
        <location line="+8"/>
        <location line="+3"/>
        <location line="+23"/>
        <source>nT</source>
        <translation>nT</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cleaning: tmi_cal</source>
        <translation>Nettoyage&#xa0;: tmi_cal</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>as calibrated</source>
        <translation>étalonné</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cleaned</source>
        <translation>nettoyé</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowExports.cpp" line="-55"/>
        <source>Save the project first: the report is of the saved project</source>
        <translation>Enregistrez d&apos;abord le projet : le rapport porte sur le projet enregistré</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Writing the QA report</source>
        <translation>Rédaction du rapport qualité</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The report could not be written.</source>
        <translation>Le rapport n&apos;a pas pu être écrit.</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowDisplay.cpp" line="-229"/>
        <source>TMI</source>
        <translation>Champ total</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>raw TMI</source>
        <translation>champ total brut</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Heading</source>
        <translation>Cap</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+4"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>heading</source>
        <translation>cap</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>pitch</source>
        <translation>tangage</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>roll</source>
        <translation>roulis</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Depth</source>
        <translation>Immersion</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>depth</source>
        <translation>immersion</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>seabed (depth + altitude)</source>
        <translation>fond (immersion + altitude)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 samples</source>
        <translation>%1 échantillons</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowCleaning.cpp" line="-117"/>
        <source>FoM %1</source>
        <translation>FoM %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowDisplay.cpp" line="+33"/>
        <source>calibrated TMI</source>
        <translation>champ total étalonné</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>calibrated</source>
        <translation>étalonné</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>filtered preview</source>
        <translation>aperçu filtré</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Preview: %1</source>
        <translation>Aperçu&#xa0;: %1</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Anomaly</source>
        <translation>Anomalie</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No anomaly here: only the survey lines are processed</source>
        <translation>Pas d’anomalie ici : seuls les profils du levé sont traités</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>anomaly</source>
        <translation>anomalie</translation>
    </message>
    <message>
        <location line="+79"/>
        <source>%1[*] — auvmag workstation</source>
        <translation>%1[*] — station de travail auvmag</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowViews.cpp" line="+13"/>
        <source>FoM added (%1 s); Ctrl+Z undoes</source>
        <translation>FoM ajoutée (%1 s)&#xa0;; Ctrl+Z pour annuler</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>FoM added from the lasso</source>
        <translation>FoM ajoutée au lasso</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowActions.cpp" line="+53"/>
        <source>(none)</source>
        <translation>(aucun)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Clear List</source>
        <translation>Effacer la liste</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowTargets.cpp" line="-30"/>
        <source>Targets</source>
        <translation>Cibles</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>Gridding and detecting targets</source>
        <translation>Maillage et détection des cibles</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Detecting targets</source>
        <translation>Détection des cibles</translation>
    </message>
    <message numerus="yes">
        <location line="+21"/>
        <source>%n target(s) detected above %1 nT/m</source>
        <translation>
            <numerusform>%n cible détectée au-dessus de %1 nT/m</numerusform>
            <numerusform>%n cibles détectées au-dessus de %1 nT/m</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+17"/>
        <source>%n target(s) on %1 above %2 nT/m (noise %3 nT/m): %4 accepted, %5 rejected</source>
        <translation>
            <numerusform>%n cible sur %1 au-dessus de %2 nT/m (bruit %3 nT/m) : %4 acceptée(s), %5 rejetée(s)</numerusform>
            <numerusform>%n cibles sur %1 au-dessus de %2 nT/m (bruit %3 nT/m) : %4 acceptée(s), %5 rejetée(s)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>%n saved verdict(s) match no target now.</source>
        <translation>
            <numerusform>%n verdict enregistré ne correspond plus à aucune cible.</numerusform>
            <numerusform>%n verdicts enregistrés ne correspondent plus à aucune cible.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Warning: %1</source>
        <translation>Avertissement : %1</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>Select a target to see its anomaly along its lines</source>
        <translation>Sélectionnez une cible pour voir son anomalie le long de ses lignes</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Target %1: fit RMS %2 nT, σ_h %3 m, σ_depth %4 m</source>
        <translation>Cible %1 : RMS de l&apos;ajustement %2 nT, σ_h %3 m, σ_prof %4 m</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Target %1 (%2): no dipole fitted</source>
        <translation>Cible %1 (%2) : aucun dipôle ajusté</translation>
    </message>
    <message>
        <location filename="../app/workstation/MainWindowCampaign.cpp" line="+94"/>
        <source>Dives</source>
        <translation>Plongées</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+12"/>
        <source>Open Campaign</source>
        <translation>Ouvrir une campagne</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>Campaigns (*.json);;All files (*)</source>
        <translation>Campagnes (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The campaign could not be read.</source>
        <translation>La campagne n&apos;a pas pu être lue.</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>The campaign&apos;s crossovers could not be read: %1</source>
        <translation>Les recoupements de la campagne n&apos;ont pas pu être lus&#xa0;: %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Reading the campaign&apos;s tracks</source>
        <translation>Lecture des traces de la campagne</translation>
    </message>
    <message numerus="yes">
        <location line="+16"/>
        <source>Campaign %1: %n dive(s)</source>
        <translation>
            <numerusform>Campagne %1&#xa0;: %n plongée</numerusform>
            <numerusform>Campagne %1&#xa0;: %n plongées</numerusform>
        </translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Dive %1 is calibrated on dive %2&apos;s FoMs: open %2 to review them</source>
        <translation>La plongée %1 est étalonnée sur les FoM de la plongée %2&#xa0;: ouvrez %2 pour les contrôler</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Running the campaign</source>
        <translation>Exécution de la campagne</translation>
    </message>
    <message numerus="yes">
        <location line="+6"/>
        <source>Campaign run: %n dive(s) and the merge</source>
        <translation>
            <numerusform>Campagne exécutée&#xa0;: %n plongée et la fusion</numerusform>
            <numerusform>Campagne exécutée&#xa0;: %n plongées et la fusion</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>auvmag::workstation::SurveyDocument</name>
    <message>
        <location filename="../app/workstation/SurveyDocument.cpp" line="+132"/>
        <source>No interval to add</source>
        <translation>Aucun intervalle à ajouter</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 overlaps FoM %2 (%3): not added. Overlapping FoMs would count the shared samples twice; remove FoM %2 first to replace it.</source>
        <translation>%1 chevauche la FoM %2 (%3) : non ajoutée. Des FoM qui se chevauchent compteraient deux fois les échantillons communs ; supprimez d&apos;abord la FoM %2 pour la remplacer.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 and %2 overlap: neither is added</source>
        <translation>%1 et %2 se chevauchent : aucune n&apos;est ajoutée</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No samples in %1: not added</source>
        <translation>Aucun échantillon dans %1 : non ajoutée</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Add FoM %1</source>
        <translation>Ajouter la FoM %1</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Add %n FoM(s)</source>
        <translation>
            <numerusform>Ajouter %n FoM</numerusform>
            <numerusform>Ajouter %n FoM</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Remove FoM %1</source>
        <translation>Supprimer la FoM %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Use FoM %1</source>
        <translation>Utiliser la FoM %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Leave out FoM %1</source>
        <translation>Écarter la FoM %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/SurveyDocumentCleaning.cpp" line="+40"/>
        <source>masked by the analyst</source>
        <translation>masqué par l’analyste</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Add mask %1</source>
        <translation>Ajouter le masque %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Remove mask %1</source>
        <translation>Supprimer le masque %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Reason of mask %1</source>
        <translation>Motif du masque %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Unmark a spike</source>
        <translation>Retirer un pic ajouté</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+12"/>
        <source>Flag a spike again</source>
        <translation>Marquer de nouveau un pic</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>Keep a spike</source>
        <translation>Conserver un pic</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Mark a spike</source>
        <translation>Ajouter un pic</translation>
    </message>
    <message>
        <location filename="../app/workstation/SurveyDocumentTargets.cpp" line="+78"/>
        <source>Accept target %1</source>
        <translation>Accepter la cible %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reject target %1</source>
        <translation>Rejeter la cible %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clear the verdict on target %1</source>
        <translation>Retirer le verdict sur la cible %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Comment on target %1</source>
        <translation>Commenter la cible %1</translation>
    </message>
</context>
</TS>
