<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="sv_SE">
<context>
    <name>Parameters</name>
    <message>
        <source>Steady gaze</source>
        <translation>Stadig blick</translation>
    </message>
    <message>
        <source>Window t0</source>
        <translation>Fönster t0</translation>
    </message>
    <message>
        <source>Yaw threshold</source>
        <translation>Tröskel för gir</translation>
    </message>
    <message>
        <source>Pitch threshold</source>
        <translation>Tröskel för tippning</translation>
    </message>
    <message>
        <source>Zero-disparity filter</source>
        <translation>Nolldisparitetsfilter</translation>
    </message>
    <message>
        <source>Fovea radius at 320 px</source>
        <translation>Fovearadie vid 320 px</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Sökning</translation>
    </message>
    <message>
        <source>Stepping search from</source>
        <translation>Stegvis sökning från</translation>
    </message>
    <message>
        <source>Stepping search to</source>
        <translation>Stegvis sökning till</translation>
    </message>
    <message>
        <source>Step along the line</source>
        <translation>Steg längs linjen</translation>
    </message>
    <message>
        <source>Fast search from</source>
        <translation>Snabb sökning från</translation>
    </message>
    <message>
        <source>Fast search to</source>
        <translation>Snabb sökning till</translation>
    </message>
    <message>
        <source>Show the object for</source>
        <translation>Visa föremålet i</translation>
    </message>
    <message>
        <source>Settle timeout</source>
        <translation>Insvängningstid</translation>
    </message>
    <message>
        <source>Control</source>
        <translation>Reglering</translation>
    </message>
    <message>
        <source>Watchdog</source>
        <translation>Vakthund</translation>
    </message>
    <message>
        <source>Joint limit margin</source>
        <translation>Marginal till ledgränser</translation>
    </message>
    <message>
        <source>Attention</source>
        <translation>Uppmärksamhet</translation>
    </message>
    <message>
        <source>Attention after</source>
        <translation>Uppmärksamhet efter</translation>
    </message>
    <message>
        <source>Person lost after</source>
        <translation>Person förlorad efter</translation>
    </message>
    <message>
        <source>Particle noise w at 320 px</source>
        <translation>Partikelbrus w vid 320 px</translation>
    </message>
    <message>
        <source>Presence threshold p_o</source>
        <translation>Närvarotröskel p_o</translation>
    </message>
    <message>
        <source>Keep tracking down to p_o</source>
        <translation>Fortsätt följa ned till p_o</translation>
    </message>
    <message>
        <source>Ego-motion gain k_v</source>
        <translation>Egenrörelseförstärkning k_v</translation>
    </message>
    <message>
        <source>Pan/tilt gain</source>
        <translation>Förstärkning panorering/lutning</translation>
    </message>
    <message>
        <source>Aim ahead by</source>
        <translation>Sikta före med</translation>
    </message>
    <message>
        <source>Kalman process noise</source>
        <translation>Kalman-processbrus</translation>
    </message>
    <message>
        <source>Same fixation within</source>
        <translation>Samma fixering inom</translation>
    </message>
    <message>
        <source>Still skin is background from p_s</source>
        <translation>Stilla hud är bakgrund från p_s</translation>
    </message>
</context>
<context>
    <name>ag::AttentionPlot</name>
    <message>
        <source>Attention: p_o of the particle filters</source>
        <translation>Uppmärksamhet: partikelfiltrens p_o</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tid (s)</translation>
    </message>
    <message>
        <source>p_o</source>
        <translation>p_o</translation>
    </message>
    <message>
        <source>left</source>
        <translation>vänster</translation>
    </message>
    <message>
        <source>right</source>
        <translation>höger</translation>
    </message>
    <message>
        <source>threshold</source>
        <translation>tröskel</translation>
    </message>
    <message>
        <source>tracking</source>
        <translation>följer</translation>
    </message>
</context>
<context>
    <name>ag::BehaviourPanel</name>
    <message>
        <source>Idle</source>
        <translation>Vila</translation>
    </message>
    <message>
        <source>Tracking the head</source>
        <translation>Följer huvudet</translation>
    </message>
    <message>
        <source>Waiting for a steady gaze</source>
        <translation>Väntar på en stadig blick</translation>
    </message>
    <message>
        <source>Moving to the gaze line</source>
        <translation>Rör sig till blicklinjen</translation>
    </message>
    <message>
        <source>Searching the gaze line</source>
        <translation>Söker längs blicklinjen</translation>
    </message>
    <message>
        <source>Showing the object</source>
        <translation>Visar föremålet</translation>
    </message>
    <message>
        <source>Returning to the face</source>
        <translation>Återvänder till ansiktet</translation>
    </message>
    <message>
        <source>state: %1</source>
        <translation>tillstånd: %1</translation>
    </message>
    <message>
        <source>steady gaze</source>
        <translation>stadig blick</translation>
    </message>
    <message>
        <source>gaze no longer steady</source>
        <translation>blicken inte längre stadig</translation>
    </message>
    <message>
        <source>motion onset</source>
        <translation>rörelse börjar</translation>
    </message>
    <message>
        <source>motion done</source>
        <translation>rörelse klar</translation>
    </message>
    <message>
        <source>search started</source>
        <translation>sökning startad</translation>
    </message>
    <message>
        <source>object found</source>
        <translation>föremål hittat</translation>
    </message>
    <message>
        <source>joint limit</source>
        <translation>ledgräns</translation>
    </message>
    <message>
        <source>watchdog: holding</source>
        <translation>vakthund: håller läget</translation>
    </message>
    <message>
        <source>settle timeout</source>
        <translation>insvängningstiden överskriden</translation>
    </message>
    <message>
        <source>manual control</source>
        <translation>manuell styrning</translation>
    </message>
    <message>
        <source>behaviour in control</source>
        <translation>beteendet styr</translation>
    </message>
    <message>
        <source>motors stopped</source>
        <translation>motorerna stoppade</translation>
    </message>
    <message>
        <source>error</source>
        <translation>fel</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <source>event</source>
        <translation>händelse</translation>
    </message>
    <message>
        <source>detail</source>
        <translation>detalj</translation>
    </message>
    <message>
        <source>Gaining attention</source>
        <translation>Fångar uppmärksamhet</translation>
    </message>
    <message>
        <source>Tracking the person</source>
        <translation>Följer personen</translation>
    </message>
    <message>
        <source>attention: a person</source>
        <translation>uppmärksamhet: en person</translation>
    </message>
    <message>
        <source>person lost</source>
        <translation>personen borta</translation>
    </message>
    <message>
        <source>gaze measurements lost</source>
        <translation>blickmätningen förlorad</translation>
    </message>
    <message>
        <source>search skipped</source>
        <translation>sökning överhoppad</translation>
    </message>
    <message>
        <source>candidates checked</source>
        <translation>kandidater kontrollerade</translation>
    </message>
    <message>
        <source>motors disconnected</source>
        <translation>motorerna frånkopplade</translation>
    </message>
    <message>
        <source>motor fault</source>
        <translation>motorfel</translation>
    </message>
    <message>
        <source>motors answering again</source>
        <translation>motorerna svarar igen</translation>
    </message>
    <message>
        <source>motors reconnected</source>
        <translation>motorerna återanslutna</translation>
    </message>
    <message>
        <source>reconnecting failed</source>
        <translation>återanslutningen misslyckades</translation>
    </message>
    <message>
        <source>torque on</source>
        <translation>vridmoment på</translation>
    </message>
    <message>
        <source>torque off</source>
        <translation>vridmoment av</translation>
    </message>
    <message>
        <source>torque switch failed</source>
        <translation>vridmomentet kunde inte växlas</translation>
    </message>
    <message>
        <source>bad input</source>
        <translation>ogiltig indata</translation>
    </message>
    <message>
        <source>no face found</source>
        <translation>inget ansikte hittat</translation>
    </message>
    <message>
        <source>only a doubtful face found</source>
        <translation>bara ett osäkert ansikte hittat</translation>
    </message>
    <message>
        <source>face too small</source>
        <translation>ansiktet för litet</translation>
    </message>
    <message>
        <source>stereo match failed</source>
        <translation>stereomatchning misslyckades</translation>
    </message>
    <message>
        <source>not a plausible face</source>
        <translation>inget rimligt ansikte</translation>
    </message>
    <message>
        <source>Face: tracked</source>
        <translation>Ansikte: följs</translation>
    </message>
    <message>
        <source>Face: lost, searching</source>
        <translation>Ansikte: förlorat, söker</translation>
    </message>
    <message>
        <source>Face: no model yet</source>
        <translation>Ansikte: ingen modell ännu</translation>
    </message>
    <message>
        <source>Face: no model yet; a face in view for %1 s, %2 attempts, last: %3</source>
        <translation>Ansikte: ingen modell ännu; ett ansikte i bild i %1 s, %2 försök, senast: %3</translation>
    </message>
    <message>
        <source>Face: no model yet; no face found in %1 s, %2 attempts</source>
        <translation>Ansikte: ingen modell ännu; inget ansikte hittat på %1 s, %2 försök</translation>
    </message>
</context>
<context>
    <name>ag::BoardPage</name>
    <message>
        <source>Board: %1</source>
        <translation>Mönster: %1</translation>
    </message>
    <message>
        <source>Zooms: %1</source>
        <translation>Zoomnivåer: %1</translation>
    </message>
    <message>
        <source>Stations: %1</source>
        <translation>Stationer: %1</translation>
    </message>
    <message>
        <source>Board</source>
        <translation>Mönster</translation>
    </message>
    <message>
        <source>The calibration board, the zooms to calibrate and the board&apos;s stations.</source>
        <translation>Kalibreringsmönstret, zoomnivåerna som ska kalibreras och mönstrets stationer.</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Källa</translation>
    </message>
    <message>
        <source>Zooms</source>
        <translation>Zoomnivåer</translation>
    </message>
    <message>
        <source>Stations</source>
        <translation>Stationer</translation>
    </message>
    <message>
        <source>Zoom sweep steps</source>
        <translation>Steg i zoomsvepet</translation>
    </message>
    <message>
        <source>chessboard:COLSxROWS:SQUARE_M (inner corners) or charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT (squares)</source>
        <translation>chessboard:KOLUMNERxRADER:RUTA_M (inre hörn) eller charuco:KOLUMNERxRADER:RUTA_M:MARKÖR_M:DICT (rutor)</translation>
    </message>
    <message>
        <source>all, or station numbers and ranges such as 0-9,12</source>
        <translation>all, eller stationsnummer och intervall som 0-9,12</translation>
    </message>
    <message numerus="yes">
        <source>At every station the board stands still while the head steps through the zooms and takes a stereo view at each; at the first station it also sweeps the zoom to find the zoom centre (0: no sweep). The source has %n station(s).</source>
        <translation>
            <numerusform>Vid varje station står mönstret stilla medan huvudet stegar genom zoomnivåerna och tar en stereovy vid varje; vid den första stationen sveper det även zoomen för att hitta zoomcentrum (0: inget svep). Källan har %n station.</numerusform>
            <numerusform>Vid varje station står mönstret stilla medan huvudet stegar genom zoomnivåerna och tar en stereovy vid varje; vid den första stationen sveper det även zoomen för att hitta zoomcentrum (0: inget svep). Källan har %n stationer.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (%2 corners): %3 stations x %4 zooms = %5 stereo views</source>
        <translation>%1 (%2 hörn): %3 stationer x %4 zoomnivåer = %5 stereovyer</translation>
    </message>
    <message>
        <source>a zoom sweep of %1 steps at station %2</source>
        <translation>ett zoomsvep i %1 steg vid station %2</translation>
    </message>
    <message>
        <source>the source&apos;s zoom goes to %1x only</source>
        <translation>källans zoom når bara %1x</translation>
    </message>
    <message>
        <source>Head-motion stations: %1</source>
        <translation>Huvudrörelsestationer: %1</translation>
    </message>
    <message numerus="yes">
        <source>the head moving through %1 joint states at each of %n station(s)</source>
        <translation>
            <numerusform>huvudet rör sig genom %1 ledlägen vid %n station</numerusform>
            <numerusform>huvudet rör sig genom %1 ledlägen vid var och en av %n stationer</numerusform>
        </translation>
    </message>
    <message>
        <source>Head-motion stations</source>
        <translation>Huvudrörelsestationer</translation>
    </message>
    <message>
        <source>none, or the stations at which the board stands still while the head pans, tilts and verges through 45 joint states (the kinematic calibration)</source>
        <translation>none, eller stationerna där brädet står still medan huvudet panorerar, tiltar och vergerar genom 45 ledlägen (den kinematiska kalibreringen)</translation>
    </message>
    <message>
        <source>its check at %1 new joint states at %2x</source>
        <translation>dess kontroll i %1 nya ledlägen vid %2x</translation>
    </message>
</context>
<context>
    <name>ag::CalibrationCapturePage</name>
    <message>
        <source>Station %1, zoom %2x: skipped</source>
        <translation>Station %1, zoom %2x: hoppades över</translation>
    </message>
    <message>
        <source>Board at station %1</source>
        <translation>Mönstret vid station %1</translation>
    </message>
    <message>
        <source>left</source>
        <translation>vänster</translation>
    </message>
    <message>
        <source>right</source>
        <translation>höger</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n corner(s)</source>
        <translation>
            <numerusform>%1: %n hörn</numerusform>
            <numerusform>%1: %n hörn</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: no board</source>
        <translation>%1: inget mönster</translation>
    </message>
    <message>
        <source>Board detection: %1 ms for both images</source>
        <translation>Mönsterdetektering: %1 ms för båda bilderna</translation>
    </message>
    <message>
        <source>The board is not found in the %1 image (%2).</source>
        <translation>Mönstret hittas inte i bilden %1 (%2).</translation>
    </message>
    <message>
        <source>The corners found do not fix the board&apos;s pose: show more of the board.</source>
        <translation>De hittade hörnen bestämmer inte mönstrets läge: visa mer av mönstret.</translation>
    </message>
    <message>
        <source>This view adds nothing new at this zoom: move or tilt the board.</source>
        <translation>Den här vyn tillför inget nytt vid den här zoomen: flytta eller luta mönstret.</translation>
    </message>
    <message>
        <source>Station %1, zoom %2x: skipped (%3)</source>
        <translation>Station %1, zoom %2x: hoppades över (%3)</translation>
    </message>
    <message>
        <source>Station %1, zoom %2x: view taken by hand</source>
        <translation>Station %1, zoom %2x: vy tagen för hand</translation>
    </message>
    <message>
        <source>All stations done</source>
        <translation>Alla stationer klara</translation>
    </message>
    <message>
        <source>Station %1 (%2 of %3): zoom sweep, step %4 of %5 (%6x)</source>
        <translation>Station %1 (%2 av %3): zoomsvep, steg %4 av %5 (%6x)</translation>
    </message>
    <message>
        <source>Station %1 (%2 of %3), zoom %4x (%5 of %6)</source>
        <translation>Station %1 (%2 av %3), zoom %4x (%5 av %6)</translation>
    </message>
    <message>
        <source>Left camera&apos;s coverage at %1x</source>
        <translation>Vänster kameras täckning vid %1x</translation>
    </message>
    <message numerus="yes">
        <source>All views are taken (%n view(s)). The cameras are being calibrated: press Next.</source>
        <translation>
            <numerusform>Alla vyer är tagna (%n vy). Kamerorna kalibreras: tryck på Nästa.</numerusform>
            <numerusform>Alla vyer är tagna (%n vyer). Kamerorna kalibreras: tryck på Nästa.</numerusform>
        </translation>
    </message>
    <message>
        <source>Put the board at station %1 and hold it still, then press Next station.</source>
        <translation>Ställ mönstret vid station %1 och håll det stilla, tryck sedan på Nästa station.</translation>
    </message>
    <message>
        <source>Hold the board still: the head sweeps the zoom.</source>
        <translation>Håll mönstret stilla: huvudet sveper zoomen.</translation>
    </message>
    <message>
        <source>Hold the board still: the head takes a view at each zoom.</source>
        <translation>Håll mönstret stilla: huvudet tar en vy vid varje zoom.</translation>
    </message>
    <message>
        <source>Still missing at this zoom: %1</source>
        <translation>Saknas ännu vid den här zoomen: %1</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Ta vy</translation>
    </message>
    <message>
        <source>Show the board to both cameras; the head steps the zoom itself.</source>
        <translation>Visa mönstret för båda kamerorna; huvudet stegar zoomen själv.</translation>
    </message>
    <message>
        <source>Take the present frame as this station&apos;s view at this zoom</source>
        <translation>Ta den aktuella bilden som stationens vy vid den här zoomen</translation>
    </message>
    <message>
        <source>Skip zoom</source>
        <translation>Hoppa över zoom</translation>
    </message>
    <message>
        <source>Next station</source>
        <translation>Nästa station</translation>
    </message>
    <message>
        <source>The board is at its next place: go on</source>
        <translation>Mönstret står på nästa plats: fortsätt</translation>
    </message>
    <message>
        <source>Step the stations automatically</source>
        <translation>Stega stationerna automatiskt</translation>
    </message>
    <message>
        <source>Go on to the next station by itself, and skip a zoom that gives no view (the simulator&apos;s board)</source>
        <translation>Gå vidare till nästa station av sig själv och hoppa över en zoom som inte ger någon vy (simulatorns mönster)</translation>
    </message>
    <message>
        <source>%v of %m steps</source>
        <translation>%v av %m steg</translation>
    </message>
    <message>
        <source>Zoom sweep at %1x: the board is not found (%2)</source>
        <translation>Zoomsvep vid %1x: mönstret hittas inte (%2)</translation>
    </message>
    <message>
        <source>this capture cannot move the head</source>
        <translation>denna källa kan inte röra huvudet</translation>
    </message>
    <message>
        <source>The capture stopped: %1</source>
        <translation>Inspelningen stoppades: %1</translation>
    </message>
    <message>
        <source>Head-motion station %1: joint state %2 of %3 (%4 kept)</source>
        <translation>Huvudrörelsestation %1: ledläge %2 av %3 (%4 behållna)</translation>
    </message>
    <message>
        <source>The capture stopped: %1
Fix it, then press Back and Next to start again.</source>
        <translation>Inspelningen stoppades: %1
Åtgärda det och tryck sedan Tillbaka och Nästa för att börja om.</translation>
    </message>
    <message>
        <source>Put the board about 1 m in front of the head, centred in both images, and hold it still while the head moves (station %1); then press Next station.</source>
        <translation>Ställ brädet ungefär 1 m framför huvudet, centrerat i båda bilderna, och håll det still medan huvudet rör sig (station %1); tryck sedan Nästa station.</translation>
    </message>
    <message>
        <source>Hold the board still: the head pans, tilts and verges through its joint states.</source>
        <translation>Håll brädet still: huvudet panorerar, tiltar och vergerar genom sina ledlägen.</translation>
    </message>
    <message>
        <source>Station %1, check at %2x, joint state %3</source>
        <translation>Station %1, kontroll vid %2x, ledläge %3</translation>
    </message>
    <message>
        <source>Station %1, joint state %2</source>
        <translation>Station %1, ledläge %2</translation>
    </message>
    <message>
        <source>%1: the head cannot move there (%2)</source>
        <translation>%1: huvudet kan inte röra sig dit (%2)</translation>
    </message>
    <message>
        <source>%1: the board is not found in both images</source>
        <translation>%1: brädet hittas inte i båda bilderna</translation>
    </message>
    <message>
        <source>Head-motion station %1: check at %2x, joint state %3 of %4 (%5 kept)</source>
        <translation>Huvudrörelsestation %1: kontroll vid %2x, ledläge %3 av %4 (%5 behållna)</translation>
    </message>
    <message>
        <source>Hold the board still: the head checks its kinematics at new joint states and zooms.</source>
        <translation>Håll brädet still: huvudet kontrollerar sin kinematik i nya ledlägen och zoomnivåer.</translation>
    </message>
</context>
<context>
    <name>ag::CalibrationResultsPage</name>
    <message>
        <source>Save the calibration into</source>
        <translation>Spara kalibreringen i</translation>
    </message>
    <message>
        <source>The left camera&apos;s model is applied to the session.</source>
        <translation>Vänster kameras modell används i sessionen.</translation>
    </message>
    <message>
        <source>Nothing to apply.</source>
        <translation>Inget att använda.</translation>
    </message>
    <message>
        <source>Saved left_camera.yml and right_camera.yml into %1</source>
        <translation>Sparade left_camera.yml och right_camera.yml i %1</translation>
    </message>
    <message>
        <source>Calibrating...</source>
        <translation>Kalibrerar...</translation>
    </message>
    <message>
        <source>Not calibrated yet.</source>
        <translation>Ännu inte kalibrerad.</translation>
    </message>
    <message numerus="yes">
        <source>Stereo at %1x: baseline %2 m, RMS %3 px over %n pair(s)</source>
        <translation>
            <numerusform>Stereo vid %1x: baslinje %2 m, RMS %3 px över %n par</numerusform>
            <numerusform>Stereo vid %1x: baslinje %2 m, RMS %3 px över %n par</numerusform>
        </translation>
    </message>
    <message>
        <source>epipolar error %1 px, triangulated square sides within %2 mm</source>
        <translation>epipolärt fel %1 px, triangulerade rutsidor inom %2 mm</translation>
    </message>
    <message>
        <source>No stereo calibration.</source>
        <translation>Ingen stereokalibrering.</translation>
    </message>
    <message>
        <source>Note: the widest zoom&apos;s views could cover more: %1</source>
        <translation>Obs: vyerna vid vidaste zoom kunde täcka mer: %1</translation>
    </message>
    <message>
        <source>Every check passed: the calibration can be saved.</source>
        <translation>Alla kontroller godkända: kalibreringen kan sparas.</translation>
    </message>
    <message>
        <source>Not saved until these are fixed:</source>
        <translation>Sparas inte förrän detta är åtgärdat:</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Resultat</translation>
    </message>
    <message>
        <source>The zoom model of each camera and the stereo baseline.</source>
        <translation>Varje kameras zoommodell och stereobaslinjen.</translation>
    </message>
    <message>
        <source>Left camera</source>
        <translation>Vänster kamera</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>Höger kamera</translation>
    </message>
    <message>
        <source>Focal length f(z)</source>
        <translation>Brännvidd f(z)</translation>
    </message>
    <message>
        <source>zoom</source>
        <translation>zoom</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>fx</source>
        <translation>fx</translation>
    </message>
    <message>
        <source>fy</source>
        <translation>fy</translation>
    </message>
    <message>
        <source>fx(z) fit</source>
        <translation>fx(z)-anpassning</translation>
    </message>
    <message>
        <source>fy(z) fit</source>
        <translation>fy(z)-anpassning</translation>
    </message>
    <message>
        <source>Radial distortion k1(z)</source>
        <translation>Radiell distorsion k1(z)</translation>
    </message>
    <message>
        <source>k1</source>
        <translation>k1</translation>
    </message>
    <message>
        <source>k1(z) model</source>
        <translation>k1(z)-modell</translation>
    </message>
    <message>
        <source>Residuals of the f(z) fit</source>
        <translation>Residualer för f(z)-anpassningen</translation>
    </message>
    <message>
        <source>fx residual</source>
        <translation>fx-residual</translation>
    </message>
    <message>
        <source>fy residual</source>
        <translation>fy-residual</translation>
    </message>
    <message>
        <source>ROS camera_info files too</source>
        <translation>Även ROS camera_info-filer</translation>
    </message>
    <message>
        <source>Save...</source>
        <translation>Spara...</translation>
    </message>
    <message>
        <source>left_camera.yml and right_camera.yml (ActiveGaze camera YAML) into a folder</source>
        <translation>left_camera.yml och right_camera.yml (ActiveGaze kamera-YAML) i en mapp</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Använd</translation>
    </message>
    <message>
        <source>Use the left camera&apos;s model in the running session</source>
        <translation>Använd vänster kameras modell i den pågående sessionen</translation>
    </message>
    <message>
        <source>left</source>
        <translation>vänster</translation>
    </message>
    <message>
        <source>right</source>
        <translation>höger</translation>
    </message>
    <message>
        <source>views</source>
        <translation>vyer</translation>
    </message>
    <message>
        <source>RMS (px)</source>
        <translation>RMS (px)</translation>
    </message>
    <message>
        <source>held-out (px)</source>
        <translation>utelämnade (px)</translation>
    </message>
    <message>
        <source>A live head takes its camera file from its head file: save, then name the file as calibration.camera there</source>
        <translation>Ett live-huvud tar sin kamerafil från sin huvudfil: spara, och ange sedan filen som calibration.camera där</translation>
    </message>
    <message>
        <source>Head kinematics at %1x: %2 views, RMS %3 px (joint states left out: %4 px, epipolar %5 px), baseline %6 m</source>
        <translation>Huvudkinematik vid %1x: %2 vyer, RMS %3 px (utelämnade ledlägen: %4 px, epipolärt %5 px), baslinje %6 m</translation>
    </message>
    <message numerus="yes">
        <source>%1x: %2 px (%n pair(s))</source>
        <translation>
            <numerusform>de</numerusform>
            <numerusform>sv</numerusform>
        </translation>
    </message>
    <message>
        <source>%1x: no pair</source>
        <translation>%1x: inget par</translation>
    </message>
    <message>
        <source>Epipolar error at new joint states and zooms: %1</source>
        <translation>Epipolärt fel i nya ledlägen och zoomnivåer: %1</translation>
    </message>
</context>
<context>
    <name>ag::CalibrationWizard</name>
    <message>
        <source>tilt the board: skew coverage %1 %</source>
        <translation>luta mönstret: lutningstäckning %1 %</translation>
    </message>
    <message>
        <source>move the board nearer and farther: size coverage %1 %</source>
        <translation>flytta mönstret närmare och längre bort: storlekstäckning %1 %</translation>
    </message>
    <message>
        <source>move the board left and right: x coverage %1 %</source>
        <translation>flytta mönstret åt vänster och höger: x-täckning %1 %</translation>
    </message>
    <message>
        <source>move the board up and down: y coverage %1 %</source>
        <translation>flytta mönstret upp och ner: y-täckning %1 %</translation>
    </message>
    <message>
        <source>Calibrate cameras</source>
        <translation>Kalibrera kameror</translation>
    </message>
    <message>
        <source>The cameras are not calibrated yet.</source>
        <translation>Kamerorna är ännu inte kalibrerade.</translation>
    </message>
    <message>
        <source>Left camera</source>
        <translation>Vänster kamera</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>Höger kamera</translation>
    </message>
    <message>
        <source>%1: the calibration failed: %2</source>
        <translation>%1: kalibreringen misslyckades: %2</translation>
    </message>
    <message>
        <source>%1 at zoom %2x</source>
        <translation>%1 vid zoom %2x</translation>
    </message>
    <message>
        <source>%1: only %2 views (at least %3 are needed): take more views</source>
        <translation>%1: bara %2 vyer (minst %3 behövs): ta fler vyer</translation>
    </message>
    <message>
        <source>%1: RMS %2 px is above %3 px (wrong board, or blurred views?)</source>
        <translation>%1: RMS %2 px är över %3 px (fel mönster eller suddiga vyer?)</translation>
    </message>
    <message>
        <source>%1: views left out of the fit reproject at %2 px: the views do not constrain the camera (add varied views)</source>
        <translation>%1: vyer utanför anpassningen återprojiceras med %2 px: vyerna bestämmer inte kameran (lägg till varierade vyer)</translation>
    </message>
    <message>
        <source>Stereo: %1</source>
        <translation>Stereo: %1</translation>
    </message>
    <message>
        <source>Stereo: RMS %1 px is above %2 px (are the left and right views paired?)</source>
        <translation>Stereo: RMS %1 px är över %2 px (hör vänster och höger vyer ihop?)</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Inte sparad: %1</translation>
    </message>
    <message>
        <source>Head kinematics: no joint state gave the board in both images</source>
        <translation>Huvudkinematik: inget ledläge visade brädet i båda bilderna</translation>
    </message>
    <message>
        <source>Head kinematics: %1</source>
        <translation>Huvudkinematik: %1</translation>
    </message>
    <message>
        <source>Head kinematics: RMS %1 px is above %2 px (did the board move while the head moved?)</source>
        <translation>Huvudkinematik: RMS %1 px är över %2 px (rörde sig brädet medan huvudet rörde sig?)</translation>
    </message>
    <message>
        <source>Head kinematics: no joint states left to check the fit with</source>
        <translation>Huvudkinematik: inga ledlägen kvar att kontrollera anpassningen med</translation>
    </message>
    <message>
        <source>Head kinematics: joint states left out of the fit reproject at %1 px: the joint states do not constrain the head</source>
        <translation>Huvudkinematik: utelämnade ledlägen återprojiceras med %1 px: ledlägena bestämmer inte huvudet</translation>
    </message>
    <message>
        <source>Head kinematics at %1x: the epipolar error at new joint states is %2 px, above %3 px (the zoom model and the kinematics disagree there)</source>
        <translation>Huvudkinematik vid %1x: det epipolära felet i nya ledlägen är %2 px, över %3 px (zoommodellen och kinematiken stämmer inte överens där)</translation>
    </message>
</context>
<context>
    <name>ag::CoverageBars</name>
    <message numerus="yes">
        <source>%n view(s)</source>
        <translation>
            <numerusform>%n vy</numerusform>
            <numerusform>%n vyer</numerusform>
        </translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Storlek</translation>
    </message>
    <message>
        <source>Skew</source>
        <translation>Lutning</translation>
    </message>
</context>
<context>
    <name>ag::DeviceDialog</name>
    <message>
        <source>Refresh</source>
        <translation>Uppdatera</translation>
    </message>
    <message>
        <source>Ping servos</source>
        <translation>Pinga servona</translation>
    </message>
    <message>
        <source>Move zoom</source>
        <translation>Flytta zoomen</translation>
    </message>
    <message>
        <source>Grab frame</source>
        <translation>Ta en bild</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Enheter</translation>
    </message>
    <message>
        <source>/dev/ttyUSB0, or an emulator&apos;s link</source>
        <translation>/dev/ttyUSB0, eller en emulators länk</translation>
    </message>
    <message>
        <source>/dev/video0, a device index, or a video file</source>
        <translation>/dev/video0, ett enhetsnummer eller en videofil</translation>
    </message>
    <message>
        <source>Serial ports (servos, zoom camera)</source>
        <translation>Serieportar (servon, zoomkamera)</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Servo baud rate</source>
        <translation>Servonas baudhastighet</translation>
    </message>
    <message>
        <source>Servo IDs</source>
        <translation>Servo-ID:n</translation>
    </message>
    <message>
        <source>Zoom baud rate</source>
        <translation>Zoomens baudhastighet</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>Kameror</translation>
    </message>
    <message>
        <source>Servo IDs: a list such as 1,2,3,4</source>
        <translation>Servo-ID:n: en lista som 1,2,3,4</translation>
    </message>
    <message>
        <source>ping servos %1 on %2 at %3 baud</source>
        <translation>pinga servona %1 på %2 med %3 baud</translation>
    </message>
    <message>
        <source>move the zoom on %1 at %2 baud</source>
        <translation>flytta zoomen på %1 med %2 baud</translation>
    </message>
    <message>
        <source>grab a frame from %1</source>
        <translation>ta en bild från %1</translation>
    </message>
    <message numerus="yes">
        <source>%n serial port(s) and</source>
        <translation>
            <numerusform>%n serieport och</numerusform>
            <numerusform>%n serieportar och</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n camera(s) found</source>
        <translation>
            <numerusform>%n kamera hittad</numerusform>
            <numerusform>%n kameror hittade</numerusform>
        </translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>FAILED</source>
        <translation>MISSLYCKADES</translation>
    </message>
</context>
<context>
    <name>ag::FaceModelDialog</name>
    <message>
        <source>Right eye, outer corner</source>
        <translation>Höger öga, yttre vrå</translation>
    </message>
    <message>
        <source>Right eye, inner corner</source>
        <translation>Höger öga, inre vrå</translation>
    </message>
    <message>
        <source>Left eye, inner corner</source>
        <translation>Vänster öga, inre vrå</translation>
    </message>
    <message>
        <source>Left eye, outer corner</source>
        <translation>Vänster öga, yttre vrå</translation>
    </message>
    <message>
        <source>Mouth, right corner</source>
        <translation>Munnen, höger mungipa</translation>
    </message>
    <message>
        <source>Mouth, left corner</source>
        <translation>Munnen, vänster mungipa</translation>
    </message>
    <message>
        <source>Save face model</source>
        <translation>Spara ansiktsmodell</translation>
    </message>
    <message>
        <source>Face models (*.yml *.yaml)</source>
        <translation>Ansiktsmodeller (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>correlation %1</source>
        <translation>korrelation %1</translation>
    </message>
    <message>
        <source>no stereo match</source>
        <translation>ingen stereomatchning</translation>
    </message>
    <message>
        <source>%1 of 6 features placed</source>
        <translation>%1 av 6 punkter placerade</translation>
    </message>
    <message>
        <source>Place all six features first.</source>
        <translation>Placera först alla sex punkter.</translation>
    </message>
    <message>
        <source>The model could not be built: %1</source>
        <translation>Modellen kunde inte byggas: %1</translation>
    </message>
    <message>
        <source>The model could not be saved: %1</source>
        <translation>Modellen kunde inte sparas: %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Sparade %1</translation>
    </message>
    <message>
        <source>Face model</source>
        <translation>Ansiktsmodell</translation>
    </message>
    <message>
        <source>Click each feature in the left image (drag a point to adjust it). The right image shows its stereo match and correlation.</source>
        <translation>Klicka på varje punkt i vänster bild (dra en punkt för att justera den). Höger bild visar dess stereomatchning och korrelation.</translation>
    </message>
    <message>
        <source>Save...</source>
        <translation>Spara...</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Stäng</translation>
    </message>
</context>
<context>
    <name>ag::ImageView</name>
    <message>
        <source>No image</source>
        <translation>Ingen bild</translation>
    </message>
</context>
<context>
    <name>ag::LogPanel</name>
    <message>
        <source>Debug and above</source>
        <translation>Felsökning och uppåt</translation>
    </message>
    <message>
        <source>Info and above</source>
        <translation>Info och uppåt</translation>
    </message>
    <message>
        <source>Warnings and errors</source>
        <translation>Varningar och fel</translation>
    </message>
    <message>
        <source>Errors only</source>
        <translation>Endast fel</translation>
    </message>
</context>
<context>
    <name>ag::MainWindow</name>
    <message>
        <source>Open a scenario</source>
        <translation>Öppna ett scenario</translation>
    </message>
    <message>
        <source>Scenarios (*.json)</source>
        <translation>Scenarier (*.json)</translation>
    </message>
    <message>
        <source>Open a recording</source>
        <translation>Öppna en inspelning</translation>
    </message>
    <message>
        <source>Loading %1 ...</source>
        <translation>Läser in %1 ...</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>Kan inte öppna</translation>
    </message>
    <message>
        <source>%1 could not be opened:
%2</source>
        <translation>%1 kunde inte öppnas:
%2</translation>
    </message>
    <message>
        <source>Run stopped</source>
        <translation>Körningen stoppad</translation>
    </message>
    <message>
        <source>The run stopped with an error; the motors were stopped.
%1</source>
        <translation>Körningen avbröts av ett fel; motorerna stoppades.
%1</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>Kameror</translation>
    </message>
    <message>
        <source>Two device numbers (0,1), two video files (left.avi,right.avi),
or one side-by-side stream (a file or a device number):</source>
        <translation>Två enhetsnummer (0,1), två videofiler (vanster.avi,hoger.avi)
eller en sida-vid-sida-ström (en fil eller ett enhetsnummer):</translation>
    </message>
    <message>
        <source>loading</source>
        <translation>läser in</translation>
    </message>
    <message>
        <source>no run</source>
        <translation>ingen körning</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>pausad</translation>
    </message>
    <message>
        <source>running</source>
        <translation>körs</translation>
    </message>
    <message>
        <source>ended</source>
        <translation>avslutad</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>misslyckad</translation>
    </message>
    <message>
        <source>ActiveGaze</source>
        <translation>ActiveGaze</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Starta</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Steg</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stoppa</translation>
    </message>
    <message>
        <source>Run (F5)</source>
        <translation>Kör (F5)</translation>
    </message>
    <message>
        <source>Pause between frames (F6)</source>
        <translation>Pausa mellan bilder (F6)</translation>
    </message>
    <message>
        <source>One frame (F10)</source>
        <translation>En bild (F10)</translation>
    </message>
    <message>
        <source>Stop the motors and pause (Esc)</source>
        <translation>Stoppa motorerna och pausa (Esc)</translation>
    </message>
    <message>
        <source>Open scenario...</source>
        <translation>Öppna scenario ...</translation>
    </message>
    <message>
        <source>Open recording...</source>
        <translation>Öppna inspelning ...</translation>
    </message>
    <message>
        <source>Cameras...</source>
        <translation>Kameror ...</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Avsluta</translation>
    </message>
    <message>
        <source>Reset views</source>
        <translation>Återställ vyerna</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Arkiv</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Körning</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Visa</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Språk</translation>
    </message>
    <message>
        <source> Source: </source>
        <translation> Källa: </translation>
    </message>
    <message>
        <source> Speed: </source>
        <translation> Hastighet: </translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>så fort som möjligt</translation>
    </message>
    <message>
        <source>Scenario file...</source>
        <translation>Scenariofil ...</translation>
    </message>
    <message>
        <source>Recording...</source>
        <translation>Inspelning ...</translation>
    </message>
    <message>
        <source>Behaviour</source>
        <translation>Beteende</translation>
    </message>
    <message>
        <source>Motors</source>
        <translation>Motorer</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parametrar</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Logg</translation>
    </message>
    <message>
        <source>%1 of %2 s</source>
        <translation>%1 av %2 s</translation>
    </message>
    <message>
        <source>Steady gaze</source>
        <translation>Stadig blick</translation>
    </message>
    <message>
        <source>Attention</source>
        <translation>Uppmärksamhet</translation>
    </message>
    <message>
        <source>Face model</source>
        <translation>Ansiktsmodell</translation>
    </message>
    <message>
        <source>There is no stereo frame yet.</source>
        <translation>Det finns ingen stereobild ännu.</translation>
    </message>
    <message>
        <source>Face model from this frame...</source>
        <translation>Ansiktsmodell från den här bilden...</translation>
    </message>
    <message>
        <source>Gaze from the images</source>
        <translation>Blick från bilderna</translation>
    </message>
    <message>
        <source>Track the face and measure the eye gaze in the images instead of using the simulated gaze sensor (reopens the scenario)</source>
        <translation>Följ ansiktet och mät blicken i bilderna i stället för att använda den simulerade blicksensorn (öppnar scenariot på nytt)</translation>
    </message>
    <message>
        <source>Open a head file</source>
        <translation>Öppna en huvudfil</translation>
    </message>
    <message>
        <source>Head files (*.yml *.yaml)</source>
        <translation>Huvudfiler (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>motors</source>
        <translation>motorer</translation>
    </message>
    <message>
        <source>zoom</source>
        <translation>zoom</translation>
    </message>
    <message>
        <source>cameras</source>
        <translation>kameror</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>ok</translation>
    </message>
    <message>
        <source>Open head...</source>
        <translation>Öppna huvud ...</translation>
    </message>
    <message>
        <source>A live session on a real head: its cameras, motors and zoom</source>
        <translation>En direktsession på ett riktigt huvud: dess kameror, motorer och zoom</translation>
    </message>
    <message>
        <source>Devices...</source>
        <translation>Enheter ...</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) recorded into %1</source>
        <translation>
            <numerusform>%n bild inspelad i %1</numerusform>
            <numerusform>%n bilder inspelade i %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Record into a folder</source>
        <translation>Spela in i en mapp</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>Spela in</translation>
    </message>
    <message>
        <source>%1 already holds a recording. Replace it?</source>
        <translation>%1 innehåller redan en inspelning. Ersätta den?</translation>
    </message>
    <message>
        <source>Cannot record into %1:
%2</source>
        <translation>Kan inte spela in i %1:
%2</translation>
    </message>
    <message>
        <source>Record the run into a folder (frames, telemetry, gaze); replay it with Open recording...</source>
        <translation>Spela in körningen i en mapp (bilder, telemetri, blick); spela upp den med Öppna inspelning ...</translation>
    </message>
    <message>
        <source>Calibrate cameras</source>
        <translation>Kalibrera kameror</translation>
    </message>
    <message>
        <source>The calibration scenario could not be opened:
%1</source>
        <translation>Kalibreringsscenariot kunde inte öppnas:
%1</translation>
    </message>
    <message>
        <source>the simulated head (%1)</source>
        <translation>det simulerade huvudet (%1)</translation>
    </message>
    <message>
        <source>Calibrated camera applied</source>
        <translation>Kalibrerad kamera används</translation>
    </message>
    <message>
        <source>Calibrate cameras...</source>
        <translation>Kalibrera kameror...</translation>
    </message>
    <message>
        <source>The camera and zoom calibration wizard</source>
        <translation>Guiden för kamera- och zoomkalibrering</translation>
    </message>
    <message>
        <source>Engine camera file</source>
        <translation>Motorns kamerafil</translation>
    </message>
    <message>
        <source>Camera models (*.yml *.yaml)</source>
        <translation>Kameramodeller (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>Head kinematics file</source>
        <translation>Huvudets kinematikfil</translation>
    </message>
    <message>
        <source>Head kinematics (*.yml *.yaml)</source>
        <translation>Huvudkinematik (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>Engine camera file...</source>
        <translation>Motorns kamerafil ...</translation>
    </message>
    <message>
        <source>The camera model the engine works with in scenarios and replays (the simulator keeps the scenario&apos;s camera)</source>
        <translation>Kameramodellen som motorn arbetar med i scenarier och uppspelningar (simulatorn behåller scenariots kamera)</translation>
    </message>
    <message>
        <source>Head kinematics file...</source>
        <translation>Huvudets kinematikfil ...</translation>
    </message>
    <message>
        <source>The head geometry the engine works with in scenarios and replays (the simulator keeps the scenario&apos;s head)</source>
        <translation>Huvudgeometrin som motorn arbetar med i scenarier och uppspelningar (simulatorn behåller scenariots huvud)</translation>
    </message>
    <message>
        <source>Use the scenario&apos;s own camera and head</source>
        <translation>Använd scenariots egen kamera och huvud</translation>
    </message>
    <message>
        <source>%1 cannot be used; nothing was changed:
%2</source>
        <translation>%1 kan inte användas; inget ändrades:
%2</translation>
    </message>
    <message>
        <source>This does not fit the session open; nothing was changed:
%1</source>
        <translation>Det passar inte den öppna sessionen; inget ändrades:
%1</translation>
    </message>
    <message>
        <source>default</source>
        <translation>standard</translation>
    </message>
    <message>
        <source>A live head works with the files its head file names</source>
        <translation>Ett verkligt huvud arbetar med filerna som dess huvudfil anger</translation>
    </message>
    <message>
        <source>scenario</source>
        <translation>scenario</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>inspelning</translation>
    </message>
    <message>
        <source>calibration wizard (unsaved)</source>
        <translation>kalibreringsguiden (osparad)</translation>
    </message>
    <message>
        <source>given</source>
        <translation>given</translation>
    </message>
    <message>
        <source>The camera model and head geometry the engine works with; the simulator keeps the scenario&apos;s own (File &gt; Engine camera file..., Head kinematics file...)</source>
        <translation>Kameramodellen och huvudgeometrin som motorn arbetar med; simulatorn behåller scenariots egna (Arkiv &gt; Motorns kamerafil ..., Huvudets kinematikfil ...)</translation>
    </message>
    <message>
        <source>camera: %1</source>
        <translation>kamera: %1</translation>
    </message>
    <message>
        <source>kinematics: %1</source>
        <translation>kinematik: %1</translation>
    </message>
    <message>
        <source>The head could not be opened for calibration:
%1</source>
        <translation>Huvudet kunde inte öppnas för kalibrering:
%1</translation>
    </message>
    <message>
        <source>the live head %1 (%2)</source>
        <translation>live-huvudet %1 (%2)</translation>
    </message>
    <message>
        <source>right camera: %1</source>
        <translation>höger kamera: %1</translation>
    </message>
    <message>
        <source>ROS 2: domain %1</source>
        <translation>ROS 2: domän %1</translation>
    </message>
    <message>
        <source>ROS 2 off: %1</source>
        <translation>ROS 2 av: %1</translation>
    </message>
    <message>
        <source>Publish on ROS 2</source>
        <translation>Publicera på ROS 2</translation>
    </message>
    <message>
        <source>Publish the joint states, images, poses, markers, state and events on ROS 2 topics and take look_at, stop and resume commands (reopens the scenario)</source>
        <translation>Publicera ledvinklar, bilder, poser, markörer, tillstånd och händelser på ROS 2-ämnen och ta emot kommandona look_at, stop och resume (öppnar scenariot igen)</translation>
    </message>
</context>
<context>
    <name>ag::MotorPanel</name>
    <message>
        <source>Pan</source>
        <translation>Panorering</translation>
    </message>
    <message>
        <source>Tilt</source>
        <translation>Lutning</translation>
    </message>
    <message>
        <source>Left vergence</source>
        <translation>Vänster vergens</translation>
    </message>
    <message>
        <source>Right vergence</source>
        <translation>Höger vergens</translation>
    </message>
    <message>
        <source>Zoom</source>
        <translation>Zoom</translation>
    </message>
    <message>
        <source>Jog step</source>
        <translation>Stegstorlek</translation>
    </message>
    <message>
        <source>Manual control (suspends the behaviour)</source>
        <translation>Manuell styrning (pausar beteendet)</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Hemläge</translation>
    </message>
    <message>
        <source>Stop motors</source>
        <translation>Stoppa motorerna</translation>
    </message>
    <message>
        <source>Torque on (off: the joints are free to move by hand)</source>
        <translation>Vridmoment på (av: lederna kan flyttas för hand)</translation>
    </message>
    <message>
        <source>Reconnect motors</source>
        <translation>Återanslut motorerna</translation>
    </message>
</context>
<context>
    <name>ag::NccPlot</name>
    <message>
        <source>Fovea NCC over time</source>
        <translation>Fovea-NCC över tid</translation>
    </message>
    <message>
        <source>NCC along the gaze line</source>
        <translation>NCC längs blicklinjen</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tid (s)</translation>
    </message>
    <message>
        <source>NCC</source>
        <translation>NCC</translation>
    </message>
    <message>
        <source>distance from the person (m)</source>
        <translation>avstånd från personen (m)</translation>
    </message>
</context>
<context>
    <name>ag::ParameterPanel</name>
    <message>
        <source>Not applied: %1</source>
        <translation>Inte tillämpat: %1</translation>
    </message>
    <message>
        <source>Applied; used from the next run.</source>
        <translation>Tillämpat; gäller från nästa körning.</translation>
    </message>
    <message>
        <source>Search method</source>
        <translation>Sökmetod</translation>
    </message>
    <message>
        <source>fast (score from one stereo pair)</source>
        <translation>snabb (poäng från ett stereopar)</translation>
    </message>
    <message>
        <source>stepping (the paper&apos;s, 7.5 mm steps)</source>
        <translation>stegvis (artikelns, steg om 7,5 mm)</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Tillämpa</translation>
    </message>
    <message>
        <source>Restore defaults</source>
        <translation>Återställ standardvärden</translation>
    </message>
</context>
<context>
    <name>ag::SceneView</name>
    <message>
        <source>Reset view</source>
        <translation>Återställ vyn</translation>
    </message>
    <message>
        <source>Back to the default viewpoint (drag to orbit, wheel to zoom)</source>
        <translation>Tillbaka till standardvyn (dra för att rotera, hjulet zoomar)</translation>
    </message>
</context>
<context>
    <name>ag::SessionController</name>
    <message>
        <source>scenario %1</source>
        <translation>scenario %1</translation>
    </message>
    <message>
        <source>recording %1</source>
        <translation>inspelning %1</translation>
    </message>
    <message>
        <source>cameras</source>
        <translation>kameror</translation>
    </message>
    <message>
        <source>head %1</source>
        <translation>huvud %1</translation>
    </message>
    <message>
        <source>no session is open</source>
        <translation>ingen session är öppen</translation>
    </message>
    <message>
        <source>already recording into %1</source>
        <translation>spelar redan in i %1</translation>
    </message>
    <message>
        <source>a replay is already a recording; record the scenario or the head itself</source>
        <translation>en uppspelning är redan en inspelning; spela in scenariot eller huvudet självt</translation>
    </message>
    <message>
        <source>%1 is the scenario of this run; record into another folder</source>
        <translation>%1 är körningens scenario; spela in i en annan mapp</translation>
    </message>
</context>
<context>
    <name>ag::SigmaPlot</name>
    <message>
        <source>Steady gaze: running standard deviations</source>
        <translation>Stadig blick: löpande standardavvikelser</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tid (s)</translation>
    </message>
    <message>
        <source>sigma (deg)</source>
        <translation>sigma (grader)</translation>
    </message>
    <message>
        <source>sigma yaw</source>
        <translation>sigma gir</translation>
    </message>
    <message>
        <source>sigma pitch</source>
        <translation>sigma tippning</translation>
    </message>
    <message>
        <source>yaw threshold</source>
        <translation>tröskel gir</translation>
    </message>
    <message>
        <source>pitch threshold</source>
        <translation>tröskel tippning</translation>
    </message>
    <message>
        <source>steady</source>
        <translation>stadig</translation>
    </message>
</context>
<context>
    <name>ag::StereoView</name>
    <message>
        <source>Left camera</source>
        <translation>Vänster kamera</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>Höger kamera</translation>
    </message>
    <message>
        <source>No frame yet</source>
        <translation>Ingen bild än</translation>
    </message>
    <message>
        <source>t %1 s  frame %2  pan %3°  tilt %4°  vergence %5° / %6°  zoom %7x  grab %8 ms  behaviour %9 ms</source>
        <translation>t %1 s  bild %2  panorering %3°  lutning %4°  vergens %5° / %6°  zoom %7x  inhämtning %8 ms  beteende %9 ms</translation>
    </message>
    <message>
        <source>Camera images</source>
        <translation>Kamerabilder</translation>
    </message>
    <message>
        <source>Skin probability p_s</source>
        <translation>Hudsannolikhet p_s</translation>
    </message>
    <message>
        <source>Motion evidence p_m</source>
        <translation>Rörelsebelägg p_m</translation>
    </message>
    <message>
        <source>What the stereo view shows: the camera images or the attention evidence of each camera</source>
        <translation>Vad stereovyn visar: kamerabilderna eller varje kameras uppmärksamhetsbelägg</translation>
    </message>
</context>
<context>
    <name>ag::ZoomCentrePage</name>
    <message numerus="yes">
        <source>Calibrating the cameras... %n corner orbit(s) from the zoom sweep.</source>
        <translation>
            <numerusform>Kamerorna kalibreras... %n hörnbana från zoomsvepet.</numerusform>
            <numerusform>Kamerorna kalibreras... %n hörnbanor från zoomsvepet.</numerusform>
        </translation>
    </message>
    <message>
        <source>Not calibrated yet.</source>
        <translation>Ännu inte kalibrerad.</translation>
    </message>
    <message>
        <source>Zoom centre (%1, %2) px from %3 orbits, RMS %4 px; %5 orbits not used.</source>
        <translation>Zoomcentrum (%1, %2) px från %3 banor, RMS %4 px; %5 banor används inte.</translation>
    </message>
    <message>
        <source>No zoom sweep: the principal point of the widest zoom&apos;s fit, (%1, %2) px, is used at every zoom.</source>
        <translation>Inget zoomsvep: huvudpunkten från anpassningen vid vidaste zoom, (%1, %2) px, används vid varje zoom.</translation>
    </message>
    <message>
        <source>This camera was not calibrated: %1</source>
        <translation>Den här kameran kalibrerades inte: %1</translation>
    </message>
    <message>
        <source>Zoom centre</source>
        <translation>Zoomcentrum</translation>
    </message>
    <message>
        <source>While the zoom sweeps, every board corner moves along a line through the zoom centre.</source>
        <translation>Medan zoomen sveper rör sig varje hörn av mönstret längs en linje genom zoomcentrum.</translation>
    </message>
    <message>
        <source>Left camera</source>
        <translation>Vänster kamera</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>Höger kamera</translation>
    </message>
    <message>
        <source>Corner orbits through the zoom sweep</source>
        <translation>Hörnbanor genom zoomsvepet</translation>
    </message>
    <message>
        <source>x (px)</source>
        <translation>x (px)</translation>
    </message>
    <message>
        <source>y (px)</source>
        <translation>y (px)</translation>
    </message>
    <message>
        <source>corner positions</source>
        <translation>hörnpositioner</translation>
    </message>
    <message>
        <source>lines through the centre</source>
        <translation>linjer genom centrum</translation>
    </message>
    <message>
        <source>zoom centre</source>
        <translation>zoomcentrum</translation>
    </message>
    <message>
        <source>Each orbit&apos;s distance to its line</source>
        <translation>Varje banas avstånd till sin linje</translation>
    </message>
    <message>
        <source>corner id</source>
        <translation>hörn-id</translation>
    </message>
    <message>
        <source>RMS residual (px)</source>
        <translation>RMS-residual (px)</translation>
    </message>
    <message>
        <source>orbit residual</source>
        <translation>banresidual</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>ActiveGaze: the operator GUI for an active stereo head</source>
        <translation>ActiveGaze: operatörsgränssnittet för ett aktivt stereohuvud</translation>
    </message>
    <message>
        <source>Run this scenario (JSON).</source>
        <translation>Kör detta scenario (JSON).</translation>
    </message>
    <message>
        <source>Replay this recording.</source>
        <translation>Spela upp denna inspelning.</translation>
    </message>
    <message>
        <source>Save the window here before quitting.</source>
        <translation>Spara fönstret här innan programmet avslutas.</translation>
    </message>
    <message>
        <source>Quit after this many seconds.</source>
        <translation>Avsluta efter så här många sekunder.</translation>
    </message>
    <message>
        <source>User interface language: en, de, ja, sv.</source>
        <translation>Gränssnittets språk: en, de, ja, sv.</translation>
    </message>
    <message>
        <source>Simulation speed (1 = real time, 0 = fastest).</source>
        <translation>Simuleringshastighet (1 = realtid, 0 = snabbast).</translation>
    </message>
    <message>
        <source>--quit-after needs a number of seconds from 0 to 1000000</source>
        <translation>--quit-after behöver ett antal sekunder från 0 till 1000000</translation>
    </message>
    <message>
        <source>--speed needs a number from 0 to 100</source>
        <translation>--speed behöver ett tal från 0 till 100</translation>
    </message>
    <message>
        <source>no such scenario file: %1</source>
        <translation>scenariofilen finns inte: %1</translation>
    </message>
    <message>
        <source>unknown language &apos;%1&apos; (en, de, ja, sv)</source>
        <translation>okänt språk &apos;%1&apos; (en, de, ja, sv)</translation>
    </message>
    <message>
        <source>--screenshot needs --quit-after</source>
        <translation>--screenshot behöver --quit-after</translation>
    </message>
    <message>
        <source>What the stereo view shows: images, skin or motion.</source>
        <translation>Vad stereovyn visar: images (bilder), skin (hud) eller motion (rörelse).</translation>
    </message>
    <message>
        <source>The plot tab shown: steady or attention.</source>
        <translation>Diagramfliken som visas: steady (stadig blick) eller attention (uppmärksamhet).</translation>
    </message>
    <message>
        <source>--layer must be images, skin or motion</source>
        <translation>--layer måste vara images, skin eller motion</translation>
    </message>
    <message>
        <source>--plot must be steady or attention</source>
        <translation>--plot måste vara steady eller attention</translation>
    </message>
    <message>
        <source>Where a scenario&apos;s gaze comes from: simulated (the sensor) or vision (the images).</source>
        <translation>Varifrån ett scenarios blick kommer: simulated (sensorn) eller vision (bilderna).</translation>
    </message>
    <message>
        <source>--gaze-source must be simulated or vision</source>
        <translation>--gaze-source måste vara simulated eller vision</translation>
    </message>
    <message>
        <source>A live session on this head file (its cameras, motors and zoom).</source>
        <translation>En direktsession med den här huvudfilen (dess kameror, motorer och zoom).</translation>
    </message>
    <message>
        <source>The camera model the engine works with in the scenario or replay (YAML).</source>
        <translation>Kameramodellen som motorn arbetar med i scenariot eller uppspelningen (YAML).</translation>
    </message>
    <message>
        <source>The head geometry the engine works with in the scenario or replay (YAML).</source>
        <translation>Huvudgeometrin som motorn arbetar med i scenariot eller uppspelningen (YAML).</translation>
    </message>
    <message>
        <source>The right camera&apos;s own model, when it differs from --camera&apos;s (YAML).</source>
        <translation>Den högra kamerans egen modell, när den skiljer sig från --cameras (YAML).</translation>
    </message>
    <message>
        <source>--camera, --right-camera and --kinematics are for scenarios and recordings; a head takes its files from its head file</source>
        <translation>--camera, --right-camera och --kinematics gäller scenarier och inspelningar; ett huvud tar sina filer från sin huvudfil</translation>
    </message>
    <message>
        <source>Publish on ROS 2 topics and take look_at, stop and resume commands (docs/ros2.md; Run &gt; Publish on ROS 2).</source>
        <translation>Publicera på ROS 2-ämnen och ta emot kommandona look_at, stop och resume (docs/ros2.md; Körning &gt; Publicera på ROS 2).</translation>
    </message>
    <message>
        <source>The ROS 2 domain id, 0-232 (default: ROS_DOMAIN_ID, else 0).</source>
        <translation>ROS 2-domänens id, 0-232 (standard: ROS_DOMAIN_ID, annars 0).</translation>
    </message>
    <message>
        <source>Keep every DDS packet on this machine (loopback, no multicast).</source>
        <translation>Håll varje DDS-paket på den här datorn (loopback, ingen multicast).</translation>
    </message>
    <message>
        <source>Also publish the stereo images, at most HZ a second.</source>
        <translation>Publicera även stereobilderna, högst HZ per sekund.</translation>
    </message>
    <message>
        <source>--ros2-domain must be a whole number from 0 to 232</source>
        <translation>--ros2-domain måste vara ett heltal från 0 till 232</translation>
    </message>
    <message>
        <source>--ros2-images needs 0 to 1000 Hz</source>
        <translation>--ros2-images behöver 0 till 1000 Hz</translation>
    </message>
</context>
</TS>
