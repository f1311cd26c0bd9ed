<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>Parameters</name>
    <message>
        <source>Steady gaze</source>
        <translation>Ruhiger Blick</translation>
    </message>
    <message>
        <source>Window t0</source>
        <translation>Fenster t0</translation>
    </message>
    <message>
        <source>Yaw threshold</source>
        <translation>Schwelle Gierwinkel</translation>
    </message>
    <message>
        <source>Pitch threshold</source>
        <translation>Schwelle Nickwinkel</translation>
    </message>
    <message>
        <source>Zero-disparity filter</source>
        <translation>Nulldisparitätsfilter</translation>
    </message>
    <message>
        <source>Fovea radius at 320 px</source>
        <translation>Fovea-Radius bei 320 px</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Suche</translation>
    </message>
    <message>
        <source>Stepping search from</source>
        <translation>Schrittweise Suche ab</translation>
    </message>
    <message>
        <source>Stepping search to</source>
        <translation>Schrittweise Suche bis</translation>
    </message>
    <message>
        <source>Step along the line</source>
        <translation>Schritt entlang der Linie</translation>
    </message>
    <message>
        <source>Fast search from</source>
        <translation>Schnelle Suche ab</translation>
    </message>
    <message>
        <source>Fast search to</source>
        <translation>Schnelle Suche bis</translation>
    </message>
    <message>
        <source>Show the object for</source>
        <translation>Objekt zeigen für</translation>
    </message>
    <message>
        <source>Settle timeout</source>
        <translation>Einschwingzeit</translation>
    </message>
    <message>
        <source>Control</source>
        <translation>Regelung</translation>
    </message>
    <message>
        <source>Watchdog</source>
        <translation>Watchdog</translation>
    </message>
    <message>
        <source>Joint limit margin</source>
        <translation>Abstand zu Gelenkgrenzen</translation>
    </message>
    <message>
        <source>Attention</source>
        <translation>Aufmerksamkeit</translation>
    </message>
    <message>
        <source>Attention after</source>
        <translation>Aufmerksamkeit nach</translation>
    </message>
    <message>
        <source>Person lost after</source>
        <translation>Person verloren nach</translation>
    </message>
    <message>
        <source>Particle noise w at 320 px</source>
        <translation>Partikelrauschen w bei 320 px</translation>
    </message>
    <message>
        <source>Presence threshold p_o</source>
        <translation>Anwesenheitsschwelle p_o</translation>
    </message>
    <message>
        <source>Keep tracking down to p_o</source>
        <translation>Weiter verfolgen bis p_o</translation>
    </message>
    <message>
        <source>Ego-motion gain k_v</source>
        <translation>Eigenbewegungsfaktor k_v</translation>
    </message>
    <message>
        <source>Pan/tilt gain</source>
        <translation>Verstärkung Schwenken/Neigen</translation>
    </message>
    <message>
        <source>Aim ahead by</source>
        <translation>Vorhalt</translation>
    </message>
    <message>
        <source>Kalman process noise</source>
        <translation>Kalman-Prozessrauschen</translation>
    </message>
    <message>
        <source>Same fixation within</source>
        <translation>Gleiche Fixation innerhalb</translation>
    </message>
    <message>
        <source>Still skin is background from p_s</source>
        <translation>Stillstehende Haut ist Hintergrund ab p_s</translation>
    </message>
</context>
<context>
    <name>ag::AttentionPlot</name>
    <message>
        <source>Attention: p_o of the particle filters</source>
        <translation>Aufmerksamkeit: p_o der Partikelfilter</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>p_o</source>
        <translation>p_o</translation>
    </message>
    <message>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <source>threshold</source>
        <translation>Schwelle</translation>
    </message>
    <message>
        <source>tracking</source>
        <translation>Verfolgung</translation>
    </message>
</context>
<context>
    <name>ag::BehaviourPanel</name>
    <message>
        <source>Idle</source>
        <translation>Ruhezustand</translation>
    </message>
    <message>
        <source>Tracking the head</source>
        <translation>Kopf wird verfolgt</translation>
    </message>
    <message>
        <source>Waiting for a steady gaze</source>
        <translation>Warten auf ruhigen Blick</translation>
    </message>
    <message>
        <source>Moving to the gaze line</source>
        <translation>Fahrt zur Blicklinie</translation>
    </message>
    <message>
        <source>Searching the gaze line</source>
        <translation>Suche entlang der Blicklinie</translation>
    </message>
    <message>
        <source>Showing the object</source>
        <translation>Objekt wird gezeigt</translation>
    </message>
    <message>
        <source>Returning to the face</source>
        <translation>Rückkehr zum Gesicht</translation>
    </message>
    <message>
        <source>state: %1</source>
        <translation>Zustand: %1</translation>
    </message>
    <message>
        <source>steady gaze</source>
        <translation>ruhiger Blick</translation>
    </message>
    <message>
        <source>gaze no longer steady</source>
        <translation>Blick nicht mehr ruhig</translation>
    </message>
    <message>
        <source>motion onset</source>
        <translation>Bewegung beginnt</translation>
    </message>
    <message>
        <source>motion done</source>
        <translation>Bewegung beendet</translation>
    </message>
    <message>
        <source>search started</source>
        <translation>Suche gestartet</translation>
    </message>
    <message>
        <source>object found</source>
        <translation>Objekt gefunden</translation>
    </message>
    <message>
        <source>joint limit</source>
        <translation>Gelenkgrenze</translation>
    </message>
    <message>
        <source>watchdog: holding</source>
        <translation>Watchdog: Position gehalten</translation>
    </message>
    <message>
        <source>settle timeout</source>
        <translation>Einschwingzeit überschritten</translation>
    </message>
    <message>
        <source>manual control</source>
        <translation>manuelle Steuerung</translation>
    </message>
    <message>
        <source>behaviour in control</source>
        <translation>Verhalten steuert</translation>
    </message>
    <message>
        <source>motors stopped</source>
        <translation>Motoren gestoppt</translation>
    </message>
    <message>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <source>event</source>
        <translation>Ereignis</translation>
    </message>
    <message>
        <source>detail</source>
        <translation>Detail</translation>
    </message>
    <message>
        <source>Gaining attention</source>
        <translation>Aufmerksamkeit wird gewonnen</translation>
    </message>
    <message>
        <source>Tracking the person</source>
        <translation>Person wird verfolgt</translation>
    </message>
    <message>
        <source>attention: a person</source>
        <translation>Aufmerksamkeit: eine Person</translation>
    </message>
    <message>
        <source>person lost</source>
        <translation>Person verloren</translation>
    </message>
    <message>
        <source>gaze measurements lost</source>
        <translation>Blickmessung verloren</translation>
    </message>
    <message>
        <source>search skipped</source>
        <translation>Suche übersprungen</translation>
    </message>
    <message>
        <source>candidates checked</source>
        <translation>Kandidaten geprüft</translation>
    </message>
    <message>
        <source>motors disconnected</source>
        <translation>Motoren getrennt</translation>
    </message>
    <message>
        <source>motor fault</source>
        <translation>Motorfehler</translation>
    </message>
    <message>
        <source>motors answering again</source>
        <translation>Motoren antworten wieder</translation>
    </message>
    <message>
        <source>motors reconnected</source>
        <translation>Motoren wieder verbunden</translation>
    </message>
    <message>
        <source>reconnecting failed</source>
        <translation>Wiederverbinden fehlgeschlagen</translation>
    </message>
    <message>
        <source>torque on</source>
        <translation>Drehmoment an</translation>
    </message>
    <message>
        <source>torque off</source>
        <translation>Drehmoment aus</translation>
    </message>
    <message>
        <source>torque switch failed</source>
        <translation>Drehmoment-Schalten fehlgeschlagen</translation>
    </message>
    <message>
        <source>bad input</source>
        <translation>ungültige Eingabe</translation>
    </message>
    <message>
        <source>no face found</source>
        <translation>kein Gesicht gefunden</translation>
    </message>
    <message>
        <source>only a doubtful face found</source>
        <translation>nur ein unsicheres Gesicht gefunden</translation>
    </message>
    <message>
        <source>face too small</source>
        <translation>Gesicht zu klein</translation>
    </message>
    <message>
        <source>stereo match failed</source>
        <translation>Stereo-Zuordnung fehlgeschlagen</translation>
    </message>
    <message>
        <source>not a plausible face</source>
        <translation>kein plausibles Gesicht</translation>
    </message>
    <message>
        <source>Face: tracked</source>
        <translation>Gesicht: verfolgt</translation>
    </message>
    <message>
        <source>Face: lost, searching</source>
        <translation>Gesicht: verloren, Suche läuft</translation>
    </message>
    <message>
        <source>Face: no model yet</source>
        <translation>Gesicht: noch kein Modell</translation>
    </message>
    <message>
        <source>Face: no model yet; a face in view for %1 s, %2 attempts, last: %3</source>
        <translation>Gesicht: noch kein Modell; ein Gesicht seit %1 s im Bild, %2 Versuche, zuletzt: %3</translation>
    </message>
    <message>
        <source>Face: no model yet; no face found in %1 s, %2 attempts</source>
        <translation>Gesicht: noch kein Modell; in %1 s kein Gesicht gefunden, %2 Versuche</translation>
    </message>
</context>
<context>
    <name>ag::BoardPage</name>
    <message>
        <source>Board: %1</source>
        <translation>Muster: %1</translation>
    </message>
    <message>
        <source>Zooms: %1</source>
        <translation>Zoomstufen: %1</translation>
    </message>
    <message>
        <source>Stations: %1</source>
        <translation>Stationen: %1</translation>
    </message>
    <message>
        <source>Board</source>
        <translation>Muster</translation>
    </message>
    <message>
        <source>The calibration board, the zooms to calibrate and the board&apos;s stations.</source>
        <translation>Das Kalibriermuster, die zu kalibrierenden Zoomstufen und die Stationen des Musters.</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>Zooms</source>
        <translation>Zoomstufen</translation>
    </message>
    <message>
        <source>Stations</source>
        <translation>Stationen</translation>
    </message>
    <message>
        <source>Zoom sweep steps</source>
        <translation>Schritte des Zoomdurchlaufs</translation>
    </message>
    <message>
        <source>chessboard:COLSxROWS:SQUARE_M (inner corners) or charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT (squares)</source>
        <translation>chessboard:SPALTENxZEILEN:FELD_M (innere Ecken) oder charuco:SPALTENxZEILEN:FELD_M:MARKER_M:DICT (Felder)</translation>
    </message>
    <message>
        <source>all, or station numbers and ranges such as 0-9,12</source>
        <translation>all oder Stationsnummern und Bereiche wie 0-9,12</translation>
    </message>
    <message numerus="yes">
        <source>At every station the board stands still while the head steps through the zooms and takes a stereo view at each; at the first station it also sweeps the zoom to find the zoom centre (0: no sweep). The source has %n station(s).</source>
        <translation>
            <numerusform>An jeder Station steht das Muster still, während der Kopf die Zoomstufen durchläuft und bei jeder eine Stereoansicht aufnimmt; an der ersten Station durchläuft er außerdem den Zoom, um das Zoomzentrum zu finden (0: kein Durchlauf). Die Quelle hat %n Station.</numerusform>
            <numerusform>An jeder Station steht das Muster still, während der Kopf die Zoomstufen durchläuft und bei jeder eine Stereoansicht aufnimmt; an der ersten Station durchläuft er außerdem den Zoom, um das Zoomzentrum zu finden (0: kein Durchlauf). Die Quelle hat %n Stationen.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (%2 corners): %3 stations x %4 zooms = %5 stereo views</source>
        <translation>%1 (%2 Ecken): %3 Stationen x %4 Zoomstufen = %5 Stereoansichten</translation>
    </message>
    <message>
        <source>a zoom sweep of %1 steps at station %2</source>
        <translation>ein Zoomdurchlauf in %1 Schritten an Station %2</translation>
    </message>
    <message>
        <source>the source&apos;s zoom goes to %1x only</source>
        <translation>der Zoom der Quelle reicht nur bis %1x</translation>
    </message>
    <message>
        <source>Head-motion stations: %1</source>
        <translation>Kopfbewegungs-Stationen: %1</translation>
    </message>
    <message numerus="yes">
        <source>the head moving through %1 joint states at each of %n station(s)</source>
        <translation>
            <numerusform>der Kopf bewegt sich durch %1 Gelenkstellungen an %n Station</numerusform>
            <numerusform>der Kopf bewegt sich durch %1 Gelenkstellungen an jeder von %n Stationen</numerusform>
        </translation>
    </message>
    <message>
        <source>Head-motion stations</source>
        <translation>Kopfbewegungs-Stationen</translation>
    </message>
    <message>
        <source>none, or the stations at which the board stands still while the head pans, tilts and verges through 45 joint states (the kinematic calibration)</source>
        <translation>none, oder die Stationen, an denen das Brett stillsteht, während der Kopf durch 45 Gelenkstellungen schwenkt, neigt und vergiert (die kinematische Kalibrierung)</translation>
    </message>
    <message>
        <source>its check at %1 new joint states at %2x</source>
        <translation>ihre Prüfung an %1 neuen Gelenkstellungen bei %2x</translation>
    </message>
</context>
<context>
    <name>ag::CalibrationCapturePage</name>
    <message>
        <source>Station %1, zoom %2x: skipped</source>
        <translation>Station %1, Zoom %2x: übersprungen</translation>
    </message>
    <message>
        <source>Board at station %1</source>
        <translation>Muster an Station %1</translation>
    </message>
    <message>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n corner(s)</source>
        <translation>
            <numerusform>%1: %n Ecke</numerusform>
            <numerusform>%1: %n Ecken</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: no board</source>
        <translation>%1: kein Muster</translation>
    </message>
    <message>
        <source>Board detection: %1 ms for both images</source>
        <translation>Mustererkennung: %1 ms für beide Bilder</translation>
    </message>
    <message>
        <source>The board is not found in the %1 image (%2).</source>
        <translation>Das Muster wird im Bild %1 nicht gefunden (%2).</translation>
    </message>
    <message>
        <source>The corners found do not fix the board&apos;s pose: show more of the board.</source>
        <translation>Die gefundenen Ecken legen die Lage des Musters nicht fest: mehr vom Muster zeigen.</translation>
    </message>
    <message>
        <source>This view adds nothing new at this zoom: move or tilt the board.</source>
        <translation>Diese Ansicht bringt bei diesem Zoom nichts Neues: das Muster verschieben oder kippen.</translation>
    </message>
    <message>
        <source>Station %1, zoom %2x: skipped (%3)</source>
        <translation>Station %1, Zoom %2x: übersprungen (%3)</translation>
    </message>
    <message>
        <source>Station %1, zoom %2x: view taken by hand</source>
        <translation>Station %1, Zoom %2x: Ansicht von Hand aufgenommen</translation>
    </message>
    <message>
        <source>All stations done</source>
        <translation>Alle Stationen erledigt</translation>
    </message>
    <message>
        <source>Station %1 (%2 of %3): zoom sweep, step %4 of %5 (%6x)</source>
        <translation>Station %1 (%2 von %3): Zoomdurchlauf, Schritt %4 von %5 (%6x)</translation>
    </message>
    <message>
        <source>Station %1 (%2 of %3), zoom %4x (%5 of %6)</source>
        <translation>Station %1 (%2 von %3), Zoom %4x (%5 von %6)</translation>
    </message>
    <message>
        <source>Left camera&apos;s coverage at %1x</source>
        <translation>Abdeckung der linken Kamera bei %1x</translation>
    </message>
    <message numerus="yes">
        <source>All views are taken (%n view(s)). The cameras are being calibrated: press Next.</source>
        <translation>
            <numerusform>Alle Ansichten sind aufgenommen (%n Ansicht). Die Kameras werden kalibriert: Weiter drücken.</numerusform>
            <numerusform>Alle Ansichten sind aufgenommen (%n Ansichten). Die Kameras werden kalibriert: Weiter drücken.</numerusform>
        </translation>
    </message>
    <message>
        <source>Put the board at station %1 and hold it still, then press Next station.</source>
        <translation>Das Muster an Station %1 stellen und ruhig halten, dann Nächste Station drücken.</translation>
    </message>
    <message>
        <source>Hold the board still: the head sweeps the zoom.</source>
        <translation>Das Muster ruhig halten: der Kopf durchläuft den Zoom.</translation>
    </message>
    <message>
        <source>Hold the board still: the head takes a view at each zoom.</source>
        <translation>Das Muster ruhig halten: der Kopf nimmt bei jedem Zoom eine Ansicht auf.</translation>
    </message>
    <message>
        <source>Still missing at this zoom: %1</source>
        <translation>Bei diesem Zoom fehlt noch: %1</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Aufnehmen</translation>
    </message>
    <message>
        <source>Show the board to both cameras; the head steps the zoom itself.</source>
        <translation>Das Muster beiden Kameras zeigen; der Kopf stellt den Zoom selbst weiter.</translation>
    </message>
    <message>
        <source>Take the present frame as this station&apos;s view at this zoom</source>
        <translation>Das aktuelle Bild als Ansicht dieser Station bei diesem Zoom nehmen</translation>
    </message>
    <message>
        <source>Skip zoom</source>
        <translation>Zoom überspringen</translation>
    </message>
    <message>
        <source>Next station</source>
        <translation>Nächste Station</translation>
    </message>
    <message>
        <source>The board is at its next place: go on</source>
        <translation>Das Muster steht an seinem nächsten Platz: weiter</translation>
    </message>
    <message>
        <source>Step the stations automatically</source>
        <translation>Stationen automatisch weiterschalten</translation>
    </message>
    <message>
        <source>Go on to the next station by itself, and skip a zoom that gives no view (the simulator&apos;s board)</source>
        <translation>Von selbst zur nächsten Station gehen und einen Zoom ohne Ansicht überspringen (das Muster des Simulators)</translation>
    </message>
    <message>
        <source>%v of %m steps</source>
        <translation>%v von %m Schritten</translation>
    </message>
    <message>
        <source>Zoom sweep at %1x: the board is not found (%2)</source>
        <translation>Zoomdurchlauf bei %1x: das Muster wird nicht gefunden (%2)</translation>
    </message>
    <message>
        <source>this capture cannot move the head</source>
        <translation>diese Aufnahme kann den Kopf nicht bewegen</translation>
    </message>
    <message>
        <source>The capture stopped: %1</source>
        <translation>Die Aufnahme wurde beendet: %1</translation>
    </message>
    <message>
        <source>Head-motion station %1: joint state %2 of %3 (%4 kept)</source>
        <translation>Kopfbewegungs-Station %1: Gelenkstellung %2 von %3 (%4 behalten)</translation>
    </message>
    <message>
        <source>The capture stopped: %1
Fix it, then press Back and Next to start again.</source>
        <translation>Die Aufnahme wurde beendet: %1
Beheben Sie das, dann Zurück und Weiter drücken, um neu zu beginnen.</translation>
    </message>
    <message>
        <source>Put the board about 1 m in front of the head, centred in both images, and hold it still while the head moves (station %1); then press Next station.</source>
        <translation>Stellen Sie das Brett etwa 1 m vor den Kopf, mittig in beiden Bildern, und halten Sie es still, während sich der Kopf bewegt (Station %1); dann Nächste Station drücken.</translation>
    </message>
    <message>
        <source>Hold the board still: the head pans, tilts and verges through its joint states.</source>
        <translation>Halten Sie das Brett still: der Kopf schwenkt, neigt und vergiert durch seine Gelenkstellungen.</translation>
    </message>
    <message>
        <source>Station %1, check at %2x, joint state %3</source>
        <translation>Station %1, Prüfung bei %2x, Gelenkstellung %3</translation>
    </message>
    <message>
        <source>Station %1, joint state %2</source>
        <translation>Station %1, Gelenkstellung %2</translation>
    </message>
    <message>
        <source>%1: the head cannot move there (%2)</source>
        <translation>%1: der Kopf kann nicht dorthin fahren (%2)</translation>
    </message>
    <message>
        <source>%1: the board is not found in both images</source>
        <translation>%1: das Brett wird nicht in beiden Bildern gefunden</translation>
    </message>
    <message>
        <source>Head-motion station %1: check at %2x, joint state %3 of %4 (%5 kept)</source>
        <translation>Kopfbewegungs-Station %1: Prüfung bei %2x, Gelenkstellung %3 von %4 (%5 behalten)</translation>
    </message>
    <message>
        <source>Hold the board still: the head checks its kinematics at new joint states and zooms.</source>
        <translation>Halten Sie das Brett still: der Kopf prüft seine Kinematik an neuen Gelenkstellungen und Zoomstufen.</translation>
    </message>
</context>
<context>
    <name>ag::CalibrationResultsPage</name>
    <message>
        <source>Save the calibration into</source>
        <translation>Kalibrierung speichern in</translation>
    </message>
    <message>
        <source>The left camera&apos;s model is applied to the session.</source>
        <translation>Das Modell der linken Kamera wird für die Sitzung übernommen.</translation>
    </message>
    <message>
        <source>Nothing to apply.</source>
        <translation>Nichts zu übernehmen.</translation>
    </message>
    <message>
        <source>Saved left_camera.yml and right_camera.yml into %1</source>
        <translation>left_camera.yml und right_camera.yml in %1 gespeichert</translation>
    </message>
    <message>
        <source>Calibrating...</source>
        <translation>Kalibriere...</translation>
    </message>
    <message>
        <source>Not calibrated yet.</source>
        <translation>Noch nicht kalibriert.</translation>
    </message>
    <message numerus="yes">
        <source>Stereo at %1x: baseline %2 m, RMS %3 px over %n pair(s)</source>
        <translation>
            <numerusform>Stereo bei %1x: Basislinie %2 m, RMS %3 px über %n Paar</numerusform>
            <numerusform>Stereo bei %1x: Basislinie %2 m, RMS %3 px über %n Paare</numerusform>
        </translation>
    </message>
    <message>
        <source>epipolar error %1 px, triangulated square sides within %2 mm</source>
        <translation>Epipolarfehler %1 px, triangulierte Feldseiten auf %2 mm genau</translation>
    </message>
    <message>
        <source>No stereo calibration.</source>
        <translation>Keine Stereokalibrierung.</translation>
    </message>
    <message>
        <source>Note: the widest zoom&apos;s views could cover more: %1</source>
        <translation>Hinweis: die Ansichten des weitesten Zooms könnten mehr abdecken: %1</translation>
    </message>
    <message>
        <source>Every check passed: the calibration can be saved.</source>
        <translation>Alle Prüfungen bestanden: die Kalibrierung kann gespeichert werden.</translation>
    </message>
    <message>
        <source>Not saved until these are fixed:</source>
        <translation>Nicht gespeichert, bis dies behoben ist:</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <source>The zoom model of each camera and the stereo baseline.</source>
        <translation>Das Zoommodell jeder Kamera und die Stereobasislinie.</translation>
    </message>
    <message>
        <source>Left camera</source>
        <translation>Linke Kamera</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>Rechte Kamera</translation>
    </message>
    <message>
        <source>Focal length f(z)</source>
        <translation>Brennweite f(z)</translation>
    </message>
    <message>
        <source>zoom</source>
        <translation>Zoom</translation>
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
        <translation>fx(z)-Anpassung</translation>
    </message>
    <message>
        <source>fy(z) fit</source>
        <translation>fy(z)-Anpassung</translation>
    </message>
    <message>
        <source>Radial distortion k1(z)</source>
        <translation>Radiale Verzeichnung k1(z)</translation>
    </message>
    <message>
        <source>k1</source>
        <translation>k1</translation>
    </message>
    <message>
        <source>k1(z) model</source>
        <translation>k1(z)-Modell</translation>
    </message>
    <message>
        <source>Residuals of the f(z) fit</source>
        <translation>Residuen der f(z)-Anpassung</translation>
    </message>
    <message>
        <source>fx residual</source>
        <translation>fx-Residuum</translation>
    </message>
    <message>
        <source>fy residual</source>
        <translation>fy-Residuum</translation>
    </message>
    <message>
        <source>ROS camera_info files too</source>
        <translation>Auch ROS-camera_info-Dateien</translation>
    </message>
    <message>
        <source>Save...</source>
        <translation>Speichern...</translation>
    </message>
    <message>
        <source>left_camera.yml and right_camera.yml (ActiveGaze camera YAML) into a folder</source>
        <translation>left_camera.yml und right_camera.yml (ActiveGaze-Kamera-YAML) in einen Ordner</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>Use the left camera&apos;s model in the running session</source>
        <translation>Das Modell der linken Kamera in der laufenden Sitzung verwenden</translation>
    </message>
    <message>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <source>views</source>
        <translation>Ansichten</translation>
    </message>
    <message>
        <source>RMS (px)</source>
        <translation>RMS (px)</translation>
    </message>
    <message>
        <source>held-out (px)</source>
        <translation>zurückgehalten (px)</translation>
    </message>
    <message>
        <source>A live head takes its camera file from its head file: save, then name the file as calibration.camera there</source>
        <translation>Ein Live-Kopf nimmt seine Kameradatei aus seiner Kopfdatei: speichern, dann die Datei dort als calibration.camera eintragen</translation>
    </message>
    <message>
        <source>Head kinematics at %1x: %2 views, RMS %3 px (joint states left out: %4 px, epipolar %5 px), baseline %6 m</source>
        <translation>Kopfkinematik bei %1x: %2 Ansichten, RMS %3 px (ausgelassene Gelenkstellungen: %4 px, epipolar %5 px), Basislinie %6 m</translation>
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
        <translation>%1x: kein Paar</translation>
    </message>
    <message>
        <source>Epipolar error at new joint states and zooms: %1</source>
        <translation>Epipolarer Fehler an neuen Gelenkstellungen und Zoomstufen: %1</translation>
    </message>
</context>
<context>
    <name>ag::CalibrationWizard</name>
    <message>
        <source>tilt the board: skew coverage %1 %</source>
        <translation>das Muster kippen: Neigungsabdeckung %1 %</translation>
    </message>
    <message>
        <source>move the board nearer and farther: size coverage %1 %</source>
        <translation>das Muster näher und weiter weg halten: Größenabdeckung %1 %</translation>
    </message>
    <message>
        <source>move the board left and right: x coverage %1 %</source>
        <translation>das Muster nach links und rechts bewegen: x-Abdeckung %1 %</translation>
    </message>
    <message>
        <source>move the board up and down: y coverage %1 %</source>
        <translation>das Muster nach oben und unten bewegen: y-Abdeckung %1 %</translation>
    </message>
    <message>
        <source>Calibrate cameras</source>
        <translation>Kameras kalibrieren</translation>
    </message>
    <message>
        <source>The cameras are not calibrated yet.</source>
        <translation>Die Kameras sind noch nicht kalibriert.</translation>
    </message>
    <message>
        <source>Left camera</source>
        <translation>Linke Kamera</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>Rechte Kamera</translation>
    </message>
    <message>
        <source>%1: the calibration failed: %2</source>
        <translation>%1: die Kalibrierung ist fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>%1 at zoom %2x</source>
        <translation>%1 bei Zoom %2x</translation>
    </message>
    <message>
        <source>%1: only %2 views (at least %3 are needed): take more views</source>
        <translation>%1: nur %2 Ansichten (mindestens %3 nötig): mehr Ansichten aufnehmen</translation>
    </message>
    <message>
        <source>%1: RMS %2 px is above %3 px (wrong board, or blurred views?)</source>
        <translation>%1: RMS %2 px liegt über %3 px (falsches Muster oder unscharfe Ansichten?)</translation>
    </message>
    <message>
        <source>%1: views left out of the fit reproject at %2 px: the views do not constrain the camera (add varied views)</source>
        <translation>%1: aus der Anpassung herausgelassene Ansichten werden mit %2 px reprojiziert: die Ansichten bestimmen die Kamera nicht (abwechslungsreichere Ansichten hinzufügen)</translation>
    </message>
    <message>
        <source>Stereo: %1</source>
        <translation>Stereo: %1</translation>
    </message>
    <message>
        <source>Stereo: RMS %1 px is above %2 px (are the left and right views paired?)</source>
        <translation>Stereo: RMS %1 px liegt über %2 px (gehören die linken und rechten Ansichten zusammen?)</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Head kinematics: no joint state gave the board in both images</source>
        <translation>Kopfkinematik: keine Gelenkstellung zeigte das Brett in beiden Bildern</translation>
    </message>
    <message>
        <source>Head kinematics: %1</source>
        <translation>Kopfkinematik: %1</translation>
    </message>
    <message>
        <source>Head kinematics: RMS %1 px is above %2 px (did the board move while the head moved?)</source>
        <translation>Kopfkinematik: RMS %1 px liegt über %2 px (hat sich das Brett bewegt, während sich der Kopf bewegte?)</translation>
    </message>
    <message>
        <source>Head kinematics: no joint states left to check the fit with</source>
        <translation>Kopfkinematik: keine Gelenkstellungen übrig, um die Anpassung zu prüfen</translation>
    </message>
    <message>
        <source>Head kinematics: joint states left out of the fit reproject at %1 px: the joint states do not constrain the head</source>
        <translation>Kopfkinematik: ausgelassene Gelenkstellungen reprojizieren mit %1 px: die Gelenkstellungen bestimmen den Kopf nicht</translation>
    </message>
    <message>
        <source>Head kinematics at %1x: the epipolar error at new joint states is %2 px, above %3 px (the zoom model and the kinematics disagree there)</source>
        <translation>Kopfkinematik bei %1x: der epipolare Fehler an neuen Gelenkstellungen ist %2 px, über %3 px (Zoommodell und Kinematik stimmen dort nicht überein)</translation>
    </message>
</context>
<context>
    <name>ag::CoverageBars</name>
    <message numerus="yes">
        <source>%n view(s)</source>
        <translation>
            <numerusform>%n Ansicht</numerusform>
            <numerusform>%n Ansichten</numerusform>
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
        <translation>Größe</translation>
    </message>
    <message>
        <source>Skew</source>
        <translation>Neigung</translation>
    </message>
</context>
<context>
    <name>ag::DeviceDialog</name>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source>Ping servos</source>
        <translation>Servos anpingen</translation>
    </message>
    <message>
        <source>Move zoom</source>
        <translation>Zoom bewegen</translation>
    </message>
    <message>
        <source>Grab frame</source>
        <translation>Bild aufnehmen</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Geräte</translation>
    </message>
    <message>
        <source>/dev/ttyUSB0, or an emulator&apos;s link</source>
        <translation>/dev/ttyUSB0 oder der Link eines Emulators</translation>
    </message>
    <message>
        <source>/dev/video0, a device index, or a video file</source>
        <translation>/dev/video0, eine Gerätenummer oder eine Videodatei</translation>
    </message>
    <message>
        <source>Serial ports (servos, zoom camera)</source>
        <translation>Serielle Schnittstellen (Servos, Zoomkamera)</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Schnittstelle</translation>
    </message>
    <message>
        <source>Servo baud rate</source>
        <translation>Baudrate der Servos</translation>
    </message>
    <message>
        <source>Servo IDs</source>
        <translation>Servo-IDs</translation>
    </message>
    <message>
        <source>Zoom baud rate</source>
        <translation>Baudrate des Zooms</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>Kameras</translation>
    </message>
    <message>
        <source>Servo IDs: a list such as 1,2,3,4</source>
        <translation>Servo-IDs: eine Liste wie 1,2,3,4</translation>
    </message>
    <message>
        <source>ping servos %1 on %2 at %3 baud</source>
        <translation>Servos %1 an %2 mit %3 Baud anpingen</translation>
    </message>
    <message>
        <source>move the zoom on %1 at %2 baud</source>
        <translation>Zoom an %1 mit %2 Baud bewegen</translation>
    </message>
    <message>
        <source>grab a frame from %1</source>
        <translation>ein Bild von %1 aufnehmen</translation>
    </message>
    <message numerus="yes">
        <source>%n serial port(s) and</source>
        <translation>
            <numerusform>%n serielle Schnittstelle und</numerusform>
            <numerusform>%n serielle Schnittstellen und</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n camera(s) found</source>
        <translation>
            <numerusform>%n Kamera gefunden</numerusform>
            <numerusform>%n Kameras gefunden</numerusform>
        </translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>FAILED</source>
        <translation>FEHLGESCHLAGEN</translation>
    </message>
</context>
<context>
    <name>ag::FaceModelDialog</name>
    <message>
        <source>Right eye, outer corner</source>
        <translation>Rechtes Auge, äußerer Winkel</translation>
    </message>
    <message>
        <source>Right eye, inner corner</source>
        <translation>Rechtes Auge, innerer Winkel</translation>
    </message>
    <message>
        <source>Left eye, inner corner</source>
        <translation>Linkes Auge, innerer Winkel</translation>
    </message>
    <message>
        <source>Left eye, outer corner</source>
        <translation>Linkes Auge, äußerer Winkel</translation>
    </message>
    <message>
        <source>Mouth, right corner</source>
        <translation>Mund, rechter Winkel</translation>
    </message>
    <message>
        <source>Mouth, left corner</source>
        <translation>Mund, linker Winkel</translation>
    </message>
    <message>
        <source>Save face model</source>
        <translation>Gesichtsmodell speichern</translation>
    </message>
    <message>
        <source>Face models (*.yml *.yaml)</source>
        <translation>Gesichtsmodelle (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>correlation %1</source>
        <translation>Korrelation %1</translation>
    </message>
    <message>
        <source>no stereo match</source>
        <translation>keine Stereo-Zuordnung</translation>
    </message>
    <message>
        <source>%1 of 6 features placed</source>
        <translation>%1 von 6 Merkmalen gesetzt</translation>
    </message>
    <message>
        <source>Place all six features first.</source>
        <translation>Zuerst alle sechs Merkmale setzen.</translation>
    </message>
    <message>
        <source>The model could not be built: %1</source>
        <translation>Das Modell konnte nicht erstellt werden: %1</translation>
    </message>
    <message>
        <source>The model could not be saved: %1</source>
        <translation>Das Modell konnte nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Face model</source>
        <translation>Gesichtsmodell</translation>
    </message>
    <message>
        <source>Click each feature in the left image (drag a point to adjust it). The right image shows its stereo match and correlation.</source>
        <translation>Klicken Sie jedes Merkmal im linken Bild an (ziehen Sie einen Punkt, um ihn zu verschieben). Das rechte Bild zeigt seine Stereo-Zuordnung und Korrelation.</translation>
    </message>
    <message>
        <source>Save...</source>
        <translation>Speichern...</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
</context>
<context>
    <name>ag::ImageView</name>
    <message>
        <source>No image</source>
        <translation>Kein Bild</translation>
    </message>
</context>
<context>
    <name>ag::LogPanel</name>
    <message>
        <source>Debug and above</source>
        <translation>Debug und höher</translation>
    </message>
    <message>
        <source>Info and above</source>
        <translation>Info und höher</translation>
    </message>
    <message>
        <source>Warnings and errors</source>
        <translation>Warnungen und Fehler</translation>
    </message>
    <message>
        <source>Errors only</source>
        <translation>Nur Fehler</translation>
    </message>
</context>
<context>
    <name>ag::MainWindow</name>
    <message>
        <source>Open a scenario</source>
        <translation>Szenario öffnen</translation>
    </message>
    <message>
        <source>Scenarios (*.json)</source>
        <translation>Szenarien (*.json)</translation>
    </message>
    <message>
        <source>Open a recording</source>
        <translation>Aufzeichnung öffnen</translation>
    </message>
    <message>
        <source>Loading %1 ...</source>
        <translation>%1 wird geladen ...</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>Öffnen nicht möglich</translation>
    </message>
    <message>
        <source>%1 could not be opened:
%2</source>
        <translation>%1 konnte nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <source>Run stopped</source>
        <translation>Lauf angehalten</translation>
    </message>
    <message>
        <source>The run stopped with an error; the motors were stopped.
%1</source>
        <translation>Der Lauf wurde mit einem Fehler beendet; die Motoren wurden gestoppt.
%1</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>Kameras</translation>
    </message>
    <message>
        <source>Two device numbers (0,1), two video files (left.avi,right.avi),
or one side-by-side stream (a file or a device number):</source>
        <translation>Zwei Gerätenummern (0,1), zwei Videodateien (links.avi,rechts.avi)
oder ein Side-by-Side-Strom (eine Datei oder eine Gerätenummer):</translation>
    </message>
    <message>
        <source>loading</source>
        <translation>wird geladen</translation>
    </message>
    <message>
        <source>no run</source>
        <translation>kein Lauf</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>pausiert</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>ended</source>
        <translation>beendet</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <source>ActiveGaze</source>
        <translation>ActiveGaze</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <source>Run (F5)</source>
        <translation>Ausführen (F5)</translation>
    </message>
    <message>
        <source>Pause between frames (F6)</source>
        <translation>Zwischen Bildern pausieren (F6)</translation>
    </message>
    <message>
        <source>One frame (F10)</source>
        <translation>Ein Bild (F10)</translation>
    </message>
    <message>
        <source>Stop the motors and pause (Esc)</source>
        <translation>Motoren stoppen und pausieren (Esc)</translation>
    </message>
    <message>
        <source>Open scenario...</source>
        <translation>Szenario öffnen ...</translation>
    </message>
    <message>
        <source>Open recording...</source>
        <translation>Aufzeichnung öffnen ...</translation>
    </message>
    <message>
        <source>Cameras...</source>
        <translation>Kameras ...</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <source>Reset views</source>
        <translation>Ansichten zurücksetzen</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Lauf</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source> Source: </source>
        <translation> Quelle: </translation>
    </message>
    <message>
        <source> Speed: </source>
        <translation> Tempo: </translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>so schnell wie möglich</translation>
    </message>
    <message>
        <source>Scenario file...</source>
        <translation>Szenariodatei ...</translation>
    </message>
    <message>
        <source>Recording...</source>
        <translation>Aufzeichnung ...</translation>
    </message>
    <message>
        <source>Behaviour</source>
        <translation>Verhalten</translation>
    </message>
    <message>
        <source>Motors</source>
        <translation>Motoren</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>%1 of %2 s</source>
        <translation>%1 von %2 s</translation>
    </message>
    <message>
        <source>Steady gaze</source>
        <translation>Ruhiger Blick</translation>
    </message>
    <message>
        <source>Attention</source>
        <translation>Aufmerksamkeit</translation>
    </message>
    <message>
        <source>Face model</source>
        <translation>Gesichtsmodell</translation>
    </message>
    <message>
        <source>There is no stereo frame yet.</source>
        <translation>Es gibt noch kein Stereobild.</translation>
    </message>
    <message>
        <source>Face model from this frame...</source>
        <translation>Gesichtsmodell aus diesem Bild...</translation>
    </message>
    <message>
        <source>Gaze from the images</source>
        <translation>Blick aus den Bildern</translation>
    </message>
    <message>
        <source>Track the face and measure the eye gaze in the images instead of using the simulated gaze sensor (reopens the scenario)</source>
        <translation>Das Gesicht verfolgen und den Blick in den Bildern messen statt den simulierten Blicksensor zu verwenden (öffnet das Szenario neu)</translation>
    </message>
    <message>
        <source>Open a head file</source>
        <translation>Kopfdatei öffnen</translation>
    </message>
    <message>
        <source>Head files (*.yml *.yaml)</source>
        <translation>Kopfdateien (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>motors</source>
        <translation>Motoren</translation>
    </message>
    <message>
        <source>zoom</source>
        <translation>Zoom</translation>
    </message>
    <message>
        <source>cameras</source>
        <translation>Kameras</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>ok</translation>
    </message>
    <message>
        <source>Open head...</source>
        <translation>Kopf öffnen ...</translation>
    </message>
    <message>
        <source>A live session on a real head: its cameras, motors and zoom</source>
        <translation>Eine Live-Sitzung an einem echten Kopf: seine Kameras, Motoren und der Zoom</translation>
    </message>
    <message>
        <source>Devices...</source>
        <translation>Geräte ...</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) recorded into %1</source>
        <translation>
            <numerusform>%n Bild in %1 aufgezeichnet</numerusform>
            <numerusform>%n Bilder in %1 aufgezeichnet</numerusform>
        </translation>
    </message>
    <message>
        <source>Record into a folder</source>
        <translation>In einen Ordner aufzeichnen</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>Aufzeichnen</translation>
    </message>
    <message>
        <source>%1 already holds a recording. Replace it?</source>
        <translation>%1 enthält bereits eine Aufzeichnung. Ersetzen?</translation>
    </message>
    <message>
        <source>Cannot record into %1:
%2</source>
        <translation>Aufzeichnen in %1 nicht möglich:
%2</translation>
    </message>
    <message>
        <source>Record the run into a folder (frames, telemetry, gaze); replay it with Open recording...</source>
        <translation>Den Lauf in einen Ordner aufzeichnen (Bilder, Telemetrie, Blick); mit Aufzeichnung öffnen ... abspielen</translation>
    </message>
    <message>
        <source>Calibrate cameras</source>
        <translation>Kameras kalibrieren</translation>
    </message>
    <message>
        <source>The calibration scenario could not be opened:
%1</source>
        <translation>Das Kalibrierszenario konnte nicht geöffnet werden:
%1</translation>
    </message>
    <message>
        <source>the simulated head (%1)</source>
        <translation>der simulierte Kopf (%1)</translation>
    </message>
    <message>
        <source>Calibrated camera applied</source>
        <translation>Kalibrierte Kamera übernommen</translation>
    </message>
    <message>
        <source>Calibrate cameras...</source>
        <translation>Kameras kalibrieren...</translation>
    </message>
    <message>
        <source>The camera and zoom calibration wizard</source>
        <translation>Der Assistent zur Kamera- und Zoomkalibrierung</translation>
    </message>
    <message>
        <source>Engine camera file</source>
        <translation>Kameradatei der Engine</translation>
    </message>
    <message>
        <source>Camera models (*.yml *.yaml)</source>
        <translation>Kameramodelle (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>Head kinematics file</source>
        <translation>Kopfkinematik-Datei</translation>
    </message>
    <message>
        <source>Head kinematics (*.yml *.yaml)</source>
        <translation>Kopfkinematik (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>Engine camera file...</source>
        <translation>Kameradatei der Engine ...</translation>
    </message>
    <message>
        <source>The camera model the engine works with in scenarios and replays (the simulator keeps the scenario&apos;s camera)</source>
        <translation>Das Kameramodell, mit dem die Engine in Szenarien und Wiedergaben arbeitet (der Simulator behält die Kamera des Szenarios)</translation>
    </message>
    <message>
        <source>Head kinematics file...</source>
        <translation>Kopfkinematik-Datei ...</translation>
    </message>
    <message>
        <source>The head geometry the engine works with in scenarios and replays (the simulator keeps the scenario&apos;s head)</source>
        <translation>Die Kopfgeometrie, mit der die Engine in Szenarien und Wiedergaben arbeitet (der Simulator behält den Kopf des Szenarios)</translation>
    </message>
    <message>
        <source>Use the scenario&apos;s own camera and head</source>
        <translation>Kamera und Kopf des Szenarios verwenden</translation>
    </message>
    <message>
        <source>%1 cannot be used; nothing was changed:
%2</source>
        <translation>%1 kann nicht verwendet werden; nichts wurde geändert:
%2</translation>
    </message>
    <message>
        <source>This does not fit the session open; nothing was changed:
%1</source>
        <translation>Das passt nicht zur geöffneten Sitzung; nichts wurde geändert:
%1</translation>
    </message>
    <message>
        <source>default</source>
        <translation>Standard</translation>
    </message>
    <message>
        <source>A live head works with the files its head file names</source>
        <translation>Ein echter Kopf arbeitet mit den Dateien, die seine Kopfdatei nennt</translation>
    </message>
    <message>
        <source>scenario</source>
        <translation>Szenario</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>Aufzeichnung</translation>
    </message>
    <message>
        <source>calibration wizard (unsaved)</source>
        <translation>Kalibrierassistent (nicht gespeichert)</translation>
    </message>
    <message>
        <source>given</source>
        <translation>vorgegeben</translation>
    </message>
    <message>
        <source>The camera model and head geometry the engine works with; the simulator keeps the scenario&apos;s own (File &gt; Engine camera file..., Head kinematics file...)</source>
        <translation>Kameramodell und Kopfgeometrie, mit denen die Engine arbeitet; der Simulator behält die des Szenarios (Datei &gt; Kameradatei der Engine ..., Kopfkinematik-Datei ...)</translation>
    </message>
    <message>
        <source>camera: %1</source>
        <translation>Kamera: %1</translation>
    </message>
    <message>
        <source>kinematics: %1</source>
        <translation>Kinematik: %1</translation>
    </message>
    <message>
        <source>The head could not be opened for calibration:
%1</source>
        <translation>Der Kopf konnte nicht zur Kalibrierung geöffnet werden:
%1</translation>
    </message>
    <message>
        <source>the live head %1 (%2)</source>
        <translation>der Live-Kopf %1 (%2)</translation>
    </message>
    <message>
        <source>right camera: %1</source>
        <translation>rechte Kamera: %1</translation>
    </message>
    <message>
        <source>ROS 2: domain %1</source>
        <translation>ROS 2: Domäne %1</translation>
    </message>
    <message>
        <source>ROS 2 off: %1</source>
        <translation>ROS 2 aus: %1</translation>
    </message>
    <message>
        <source>Publish on ROS 2</source>
        <translation>Auf ROS 2 veröffentlichen</translation>
    </message>
    <message>
        <source>Publish the joint states, images, poses, markers, state and events on ROS 2 topics and take look_at, stop and resume commands (reopens the scenario)</source>
        <translation>Gelenkstellungen, Bilder, Posen, Marker, Zustand und Ereignisse auf ROS-2-Topics veröffentlichen und die Befehle look_at, stop und resume annehmen (öffnet das Szenario neu)</translation>
    </message>
</context>
<context>
    <name>ag::MotorPanel</name>
    <message>
        <source>Pan</source>
        <translation>Schwenken</translation>
    </message>
    <message>
        <source>Tilt</source>
        <translation>Neigen</translation>
    </message>
    <message>
        <source>Left vergence</source>
        <translation>Vergenz links</translation>
    </message>
    <message>
        <source>Right vergence</source>
        <translation>Vergenz rechts</translation>
    </message>
    <message>
        <source>Zoom</source>
        <translation>Zoom</translation>
    </message>
    <message>
        <source>Jog step</source>
        <translation>Tippschritt</translation>
    </message>
    <message>
        <source>Manual control (suspends the behaviour)</source>
        <translation>Manuelle Steuerung (setzt das Verhalten aus)</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Grundstellung</translation>
    </message>
    <message>
        <source>Stop motors</source>
        <translation>Motoren stoppen</translation>
    </message>
    <message>
        <source>Torque on (off: the joints are free to move by hand)</source>
        <translation>Drehmoment an (aus: die Gelenke lassen sich von Hand bewegen)</translation>
    </message>
    <message>
        <source>Reconnect motors</source>
        <translation>Motoren neu verbinden</translation>
    </message>
</context>
<context>
    <name>ag::NccPlot</name>
    <message>
        <source>Fovea NCC over time</source>
        <translation>Fovea-NCC über der Zeit</translation>
    </message>
    <message>
        <source>NCC along the gaze line</source>
        <translation>NCC entlang der Blicklinie</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>NCC</source>
        <translation>NCC</translation>
    </message>
    <message>
        <source>distance from the person (m)</source>
        <translation>Abstand von der Person (m)</translation>
    </message>
</context>
<context>
    <name>ag::ParameterPanel</name>
    <message>
        <source>Not applied: %1</source>
        <translation>Nicht übernommen: %1</translation>
    </message>
    <message>
        <source>Applied; used from the next run.</source>
        <translation>Übernommen; gilt ab dem nächsten Lauf.</translation>
    </message>
    <message>
        <source>Search method</source>
        <translation>Suchverfahren</translation>
    </message>
    <message>
        <source>fast (score from one stereo pair)</source>
        <translation>schnell (Bewertung aus einem Stereopaar)</translation>
    </message>
    <message>
        <source>stepping (the paper&apos;s, 7.5 mm steps)</source>
        <translation>schrittweise (wie im Artikel, 7,5-mm-Schritte)</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>Restore defaults</source>
        <translation>Standardwerte</translation>
    </message>
</context>
<context>
    <name>ag::SceneView</name>
    <message>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <source>Back to the default viewpoint (drag to orbit, wheel to zoom)</source>
        <translation>Zurück zur Standardansicht (Ziehen dreht, Mausrad zoomt)</translation>
    </message>
</context>
<context>
    <name>ag::SessionController</name>
    <message>
        <source>scenario %1</source>
        <translation>Szenario %1</translation>
    </message>
    <message>
        <source>recording %1</source>
        <translation>Aufzeichnung %1</translation>
    </message>
    <message>
        <source>cameras</source>
        <translation>Kameras</translation>
    </message>
    <message>
        <source>head %1</source>
        <translation>Kopf %1</translation>
    </message>
    <message>
        <source>no session is open</source>
        <translation>keine Sitzung geöffnet</translation>
    </message>
    <message>
        <source>already recording into %1</source>
        <translation>es wird bereits in %1 aufgezeichnet</translation>
    </message>
    <message>
        <source>a replay is already a recording; record the scenario or the head itself</source>
        <translation>eine Wiedergabe ist bereits eine Aufzeichnung; das Szenario oder den Kopf selbst aufzeichnen</translation>
    </message>
    <message>
        <source>%1 is the scenario of this run; record into another folder</source>
        <translation>%1 ist das Szenario dieses Laufs; in einen anderen Ordner aufzeichnen</translation>
    </message>
</context>
<context>
    <name>ag::SigmaPlot</name>
    <message>
        <source>Steady gaze: running standard deviations</source>
        <translation>Ruhiger Blick: gleitende Standardabweichungen</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>sigma (deg)</source>
        <translation>Sigma (Grad)</translation>
    </message>
    <message>
        <source>sigma yaw</source>
        <translation>Sigma Gieren</translation>
    </message>
    <message>
        <source>sigma pitch</source>
        <translation>Sigma Nicken</translation>
    </message>
    <message>
        <source>yaw threshold</source>
        <translation>Schwelle Gieren</translation>
    </message>
    <message>
        <source>pitch threshold</source>
        <translation>Schwelle Nicken</translation>
    </message>
    <message>
        <source>steady</source>
        <translation>ruhig</translation>
    </message>
</context>
<context>
    <name>ag::StereoView</name>
    <message>
        <source>Left camera</source>
        <translation>Linke Kamera</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>Rechte Kamera</translation>
    </message>
    <message>
        <source>No frame yet</source>
        <translation>Noch kein Bild</translation>
    </message>
    <message>
        <source>t %1 s  frame %2  pan %3°  tilt %4°  vergence %5° / %6°  zoom %7x  grab %8 ms  behaviour %9 ms</source>
        <translation>t %1 s  Bild %2  Schwenk %3°  Neigung %4°  Vergenz %5° / %6°  Zoom %7x  Erfassung %8 ms  Verhalten %9 ms</translation>
    </message>
    <message>
        <source>Camera images</source>
        <translation>Kamerabilder</translation>
    </message>
    <message>
        <source>Skin probability p_s</source>
        <translation>Hautwahrscheinlichkeit p_s</translation>
    </message>
    <message>
        <source>Motion evidence p_m</source>
        <translation>Bewegungsevidenz p_m</translation>
    </message>
    <message>
        <source>What the stereo view shows: the camera images or the attention evidence of each camera</source>
        <translation>Was die Stereoansicht zeigt: die Kamerabilder oder die Aufmerksamkeitsevidenz jeder Kamera</translation>
    </message>
</context>
<context>
    <name>ag::ZoomCentrePage</name>
    <message numerus="yes">
        <source>Calibrating the cameras... %n corner orbit(s) from the zoom sweep.</source>
        <translation>
            <numerusform>Die Kameras werden kalibriert... %n Eckenbahn aus dem Zoomdurchlauf.</numerusform>
            <numerusform>Die Kameras werden kalibriert... %n Eckenbahnen aus dem Zoomdurchlauf.</numerusform>
        </translation>
    </message>
    <message>
        <source>Not calibrated yet.</source>
        <translation>Noch nicht kalibriert.</translation>
    </message>
    <message>
        <source>Zoom centre (%1, %2) px from %3 orbits, RMS %4 px; %5 orbits not used.</source>
        <translation>Zoomzentrum (%1, %2) px aus %3 Bahnen, RMS %4 px; %5 Bahnen nicht verwendet.</translation>
    </message>
    <message>
        <source>No zoom sweep: the principal point of the widest zoom&apos;s fit, (%1, %2) px, is used at every zoom.</source>
        <translation>Kein Zoomdurchlauf: der Hauptpunkt der Anpassung beim weitesten Zoom, (%1, %2) px, gilt für jeden Zoom.</translation>
    </message>
    <message>
        <source>This camera was not calibrated: %1</source>
        <translation>Diese Kamera wurde nicht kalibriert: %1</translation>
    </message>
    <message>
        <source>Zoom centre</source>
        <translation>Zoomzentrum</translation>
    </message>
    <message>
        <source>While the zoom sweeps, every board corner moves along a line through the zoom centre.</source>
        <translation>Während des Zoomdurchlaufs bewegt sich jede Ecke des Musters auf einer Geraden durch das Zoomzentrum.</translation>
    </message>
    <message>
        <source>Left camera</source>
        <translation>Linke Kamera</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>Rechte Kamera</translation>
    </message>
    <message>
        <source>Corner orbits through the zoom sweep</source>
        <translation>Eckenbahnen im Zoomdurchlauf</translation>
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
        <translation>Eckpositionen</translation>
    </message>
    <message>
        <source>lines through the centre</source>
        <translation>Geraden durch das Zentrum</translation>
    </message>
    <message>
        <source>zoom centre</source>
        <translation>Zoomzentrum</translation>
    </message>
    <message>
        <source>Each orbit&apos;s distance to its line</source>
        <translation>Abstand jeder Bahn zu ihrer Geraden</translation>
    </message>
    <message>
        <source>corner id</source>
        <translation>Ecken-ID</translation>
    </message>
    <message>
        <source>RMS residual (px)</source>
        <translation>RMS-Residuum (px)</translation>
    </message>
    <message>
        <source>orbit residual</source>
        <translation>Bahnresiduum</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>ActiveGaze: the operator GUI for an active stereo head</source>
        <translation>ActiveGaze: die Bedienoberfläche für einen aktiven Stereokopf</translation>
    </message>
    <message>
        <source>Run this scenario (JSON).</source>
        <translation>Dieses Szenario ausführen (JSON).</translation>
    </message>
    <message>
        <source>Replay this recording.</source>
        <translation>Diese Aufzeichnung abspielen.</translation>
    </message>
    <message>
        <source>Save the window here before quitting.</source>
        <translation>Das Fenster vor dem Beenden hier speichern.</translation>
    </message>
    <message>
        <source>Quit after this many seconds.</source>
        <translation>Nach so vielen Sekunden beenden.</translation>
    </message>
    <message>
        <source>User interface language: en, de, ja, sv.</source>
        <translation>Sprache der Oberfläche: en, de, ja, sv.</translation>
    </message>
    <message>
        <source>Simulation speed (1 = real time, 0 = fastest).</source>
        <translation>Simulationstempo (1 = Echtzeit, 0 = so schnell wie möglich).</translation>
    </message>
    <message>
        <source>--quit-after needs a number of seconds from 0 to 1000000</source>
        <translation>--quit-after braucht eine Sekundenzahl von 0 bis 1000000</translation>
    </message>
    <message>
        <source>--speed needs a number from 0 to 100</source>
        <translation>--speed braucht eine Zahl von 0 bis 100</translation>
    </message>
    <message>
        <source>no such scenario file: %1</source>
        <translation>Szenariodatei nicht gefunden: %1</translation>
    </message>
    <message>
        <source>unknown language &apos;%1&apos; (en, de, ja, sv)</source>
        <translation>unbekannte Sprache &apos;%1&apos; (en, de, ja, sv)</translation>
    </message>
    <message>
        <source>--screenshot needs --quit-after</source>
        <translation>--screenshot braucht --quit-after</translation>
    </message>
    <message>
        <source>What the stereo view shows: images, skin or motion.</source>
        <translation>Was die Stereoansicht zeigt: images (Bilder), skin (Haut) oder motion (Bewegung).</translation>
    </message>
    <message>
        <source>The plot tab shown: steady or attention.</source>
        <translation>Die angezeigte Diagrammseite: steady (ruhiger Blick) oder attention (Aufmerksamkeit).</translation>
    </message>
    <message>
        <source>--layer must be images, skin or motion</source>
        <translation>--layer muss images, skin oder motion sein</translation>
    </message>
    <message>
        <source>--plot must be steady or attention</source>
        <translation>--plot muss steady oder attention sein</translation>
    </message>
    <message>
        <source>Where a scenario&apos;s gaze comes from: simulated (the sensor) or vision (the images).</source>
        <translation>Woher der Blick eines Szenarios kommt: simulated (der Sensor) oder vision (die Bilder).</translation>
    </message>
    <message>
        <source>--gaze-source must be simulated or vision</source>
        <translation>--gaze-source muss simulated oder vision sein</translation>
    </message>
    <message>
        <source>A live session on this head file (its cameras, motors and zoom).</source>
        <translation>Eine Live-Sitzung mit dieser Kopfdatei (ihre Kameras, Motoren und Zoom).</translation>
    </message>
    <message>
        <source>The camera model the engine works with in the scenario or replay (YAML).</source>
        <translation>Das Kameramodell, mit dem die Engine im Szenario oder in der Wiedergabe arbeitet (YAML).</translation>
    </message>
    <message>
        <source>The head geometry the engine works with in the scenario or replay (YAML).</source>
        <translation>Die Kopfgeometrie, mit der die Engine im Szenario oder in der Wiedergabe arbeitet (YAML).</translation>
    </message>
    <message>
        <source>The right camera&apos;s own model, when it differs from --camera&apos;s (YAML).</source>
        <translation>Das eigene Modell der rechten Kamera, wenn es von dem von --camera abweicht (YAML).</translation>
    </message>
    <message>
        <source>--camera, --right-camera and --kinematics are for scenarios and recordings; a head takes its files from its head file</source>
        <translation>--camera, --right-camera und --kinematics gelten für Szenarien und Aufzeichnungen; ein Kopf nimmt seine Dateien aus seiner Kopfdatei</translation>
    </message>
    <message>
        <source>Publish on ROS 2 topics and take look_at, stop and resume commands (docs/ros2.md; Run &gt; Publish on ROS 2).</source>
        <translation>Auf ROS-2-Topics veröffentlichen und die Befehle look_at, stop und resume annehmen (docs/ros2.md; Lauf &gt; Auf ROS 2 veröffentlichen).</translation>
    </message>
    <message>
        <source>The ROS 2 domain id, 0-232 (default: ROS_DOMAIN_ID, else 0).</source>
        <translation>Die ROS-2-Domänen-ID, 0-232 (Vorgabe: ROS_DOMAIN_ID, sonst 0).</translation>
    </message>
    <message>
        <source>Keep every DDS packet on this machine (loopback, no multicast).</source>
        <translation>Jedes DDS-Paket auf diesem Rechner halten (Loopback, kein Multicast).</translation>
    </message>
    <message>
        <source>Also publish the stereo images, at most HZ a second.</source>
        <translation>Auch die Stereobilder veröffentlichen, höchstens HZ pro Sekunde.</translation>
    </message>
    <message>
        <source>--ros2-domain must be a whole number from 0 to 232</source>
        <translation>--ros2-domain muss eine ganze Zahl von 0 bis 232 sein</translation>
    </message>
    <message>
        <source>--ros2-images needs 0 to 1000 Hz</source>
        <translation>--ros2-images braucht 0 bis 1000 Hz</translation>
    </message>
</context>
</TS>
