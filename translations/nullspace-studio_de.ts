<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>FitRunner</name>
    <message>
        <source>No demonstrations were found (%1). Mark them on the timeline (right-click, Add Demonstration Here, then drag its edges) or type their frames in the Demonstrations panel.</source>
        <translation>Keine Demonstrationen gefunden (%1). Markieren Sie sie auf der Zeitleiste (Rechtsklick, Demonstration hier hinzufügen, dann die Ränder ziehen) oder tippen Sie ihre Bilder im Bereich Demonstrationen ein.</translation>
    </message>
</context>
<context>
    <name>Robot</name>
    <message>
        <source>UR5 arm</source>
        <translation>UR5-Arm</translation>
    </message>
    <message>
        <source>iCub left arm</source>
        <translation>iCub linker Arm</translation>
    </message>
    <message>
        <source>iCub left arm and torso</source>
        <translation>iCub linker Arm mit Rumpf</translation>
    </message>
</context>
<context>
    <name>Undo</name>
    <message>
        <source>Change Thresholds</source>
        <translation>Schwellwerte ändern</translation>
    </message>
    <message>
        <source>Choose Frames</source>
        <translation>Koordinatensysteme wählen</translation>
    </message>
    <message>
        <source>There is no such constraint</source>
        <translation>Diese Bedingung gibt es nicht</translation>
    </message>
    <message>
        <source>Edit %1</source>
        <translation>%1 bearbeiten</translation>
    </message>
</context>
<context>
    <name>nss::gui::CandidatePlot</name>
    <message>
        <source>No fit yet</source>
        <translation>Noch keine Anpassung</translation>
    </message>
    <message>
        <source>chosen</source>
        <translation>gewählt</translation>
    </message>
    <message>
        <source>accepted, not the simplest</source>
        <translation>akzeptiert, nicht das einfachste</translation>
    </message>
    <message>
        <source>explains too few poses</source>
        <translation>erklärt zu wenige Posen</translation>
    </message>
    <message>
        <source>%1, %2 DoF: %3 of the poses explained (%4)</source>
        <translation>%1, %2 FG: %3 der Posen erklärt (%4)</translation>
    </message>
    <message numerus="yes">
        <source>DoF of %n candidate(s)</source>
        <translation>
            <numerusform>FG von %n Kandidat</numerusform>
            <numerusform>FG von %n Kandidaten</numerusform>
        </translation>
    </message>
    <message>
        <source>required: %1</source>
        <translation>verlangt: %1</translation>
    </message>
</context>
<context>
    <name>nss::gui::ConstraintPanel</name>
    <message>
        <source>Redundant: %1</source>
        <translation>Redundant: %1</translation>
    </message>
    <message numerus="yes">
        <source>Nullspace: %1, %n DoF</source>
        <translation>
            <numerusform>Nullraum: %1, %n FG</numerusform>
            <numerusform>Nullraum: %1, %n FG</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nss::gui::ConstraintTableModel</name>
    <message>
        <source>Constraint</source>
        <translation>Bedingung</translation>
    </message>
    <message>
        <source>Constrained</source>
        <translation>Geführt</translation>
    </message>
    <message>
        <source>Fixed</source>
        <translation>Fest</translation>
    </message>
    <message>
        <source>Min</source>
        <translation>Min</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>, opposite</source>
        <translation>, entgegengesetzt</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Not a number: %1</source>
        <translation>Keine Zahl: %1</translation>
    </message>
    <message>
        <source>mm/turn</source>
        <translation>mm/Umdrehung</translation>
    </message>
    <message>
        <source>A screw: the turn and the advance along the axis are coupled by the lead.</source>
        <translation>Eine Schraube: Drehung und Vorschub entlang der Achse sind über die Steigung gekoppelt.</translation>
    </message>
    <message>
        <source>The range is a share of the height of %1/%2 (%3 mm): it scales with a taller or shorter object.</source>
        <translation>Der Bereich ist ein Anteil der Höhe von %1/%2 (%3 mm): Er skaliert mit einem höheren oder niedrigeren Objekt.</translation>
    </message>
    <message>
        <source>A screw needs a lead other than 0 mm per turn</source>
        <translation>Eine Schraube braucht eine Steigung ungleich 0 mm pro Umdrehung</translation>
    </message>
    <message>
        <source> (derived from the fit: no geometry of the object matched it)</source>
        <translation> (aus der Anpassung abgeleitet: keine Geometrie des Objekts passte)</translation>
    </message>
    <message>
        <source>Geometries of %1, the constrained body</source>
        <translation>Geometrien von %1, dem geführten Körper</translation>
    </message>
    <message>
        <source>Geometries of %1, the fixed body</source>
        <translation>Geometrien von %1, dem festen Körper</translation>
    </message>
</context>
<context>
    <name>nss::gui::DemonstrationsPanel</name>
    <message>
        <source>Take</source>
        <translation>Aufnahme</translation>
    </message>
    <message>
        <source>First frame</source>
        <translation>Erstes Bild</translation>
    </message>
    <message>
        <source>Last frame</source>
        <translation>Letztes Bild</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Länge</translation>
    </message>
    <message>
        <source>Type a frame number to move a demonstration&apos;s edge</source>
        <translation>Eine Bildnummer eintippen, um den Rand einer Demonstration zu verschieben</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Hinzufügen</translation>
    </message>
    <message>
        <source>Add a demonstration of one second at the playhead</source>
        <translation>Eine Demonstration von einer Sekunde am Abspielkopf hinzufügen</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Detect</source>
        <translation>Erkennen</translation>
    </message>
    <message>
        <source>Find the demonstrations in the takes (holds, or the stretch a low-DoF model explains)</source>
        <translation>Die Demonstrationen in den Aufnahmen finden (Haltephasen, oder den Abschnitt, den ein Modell mit wenigen FG erklärt)</translation>
    </message>
    <message>
        <source>e.g. 120-190, 420-488, 2:35-97</source>
        <translation>z. B. 120-190, 420-488, 2:35-97</translation>
    </message>
    <message>
        <source>Frame ranges as the command line&apos;s --frames takes them (2:A-B for the second take); Enter replaces the demonstrations</source>
        <translation>Bildbereiche wie bei --frames auf der Kommandozeile (2:A-B für die zweite Aufnahme); Eingabe ersetzt die Demonstrationen</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Detection: the shortest hold that counts as a demonstration</source>
        <translation>Erkennung: die kürzeste Haltephase, die als Demonstration zählt</translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation>Bilder:</translation>
    </message>
    <message>
        <source>Shortest hold:</source>
        <translation>Kürzeste Haltephase:</translation>
    </message>
    <message>
        <source>%1 frames</source>
        <translation>%1 Bilder</translation>
    </message>
    <message>
        <source>Detected: %1</source>
        <translation>Erkannt: %1</translation>
    </message>
    <message>
        <source>There is no take %1 (the project has %2).</source>
        <translation>Es gibt keine Aufnahme %1 (das Projekt hat %2).</translation>
    </message>
    <message>
        <source>The first frame (%1) comes after the last (%2).</source>
        <translation>Das erste Bild (%1) liegt nach dem letzten (%2).</translation>
    </message>
    <message>
        <source>Frames %1-%2 are not all in take %3 (frames %4-%5).</source>
        <translation>Die Bilder %1-%2 liegen nicht alle in Aufnahme %3 (Bilder %4-%5).</translation>
    </message>
    <message>
        <source>Not frame ranges: %1</source>
        <translation>Keine Bildbereiche: %1</translation>
    </message>
    <message>
        <source>Type Demonstrations</source>
        <translation>Demonstrationen eintippen</translation>
    </message>
    <message>
        <source>Add Demonstration</source>
        <translation>Demonstration hinzufügen</translation>
    </message>
    <message>
        <source>Remove Demonstration</source>
        <translation>Demonstration entfernen</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a frame number.</source>
        <translation>„%1“ ist keine Bildnummer.</translation>
    </message>
    <message>
        <source>Edit Demonstration</source>
        <translation>Demonstration bearbeiten</translation>
    </message>
    <message>
        <source>First</source>
        <translation>Erstes</translation>
    </message>
    <message>
        <source>Last</source>
        <translation>Letztes</translation>
    </message>
    <message>
        <source>Sure</source>
        <translation>Sicher</translation>
    </message>
    <message>
        <source>Confidence of the detection (0-1)</source>
        <translation>Konfidenz der Erkennung (0-1)</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Why left out</source>
        <translation>Warum ausgelassen</translation>
    </message>
    <message>
        <source>Holds the detection did not take as demonstrations; double-click one to take it in</source>
        <translation>Haltephasen, die die Erkennung nicht als Demonstration genommen hat; Doppelklick nimmt eine auf</translation>
    </message>
    <message>
        <source>Take In</source>
        <translation>Aufnehmen</translation>
    </message>
    <message>
        <source>Make the selected holds demonstrations</source>
        <translation>Die gewählten Haltephasen zu Demonstrationen machen</translation>
    </message>
    <message>
        <source>Left out: none</source>
        <translation>Ausgelassen: keine</translation>
    </message>
    <message numerus="yes">
        <source>Left out: %n hold(s)</source>
        <translation>
            <numerusform>Ausgelassen: %n Haltephase</numerusform>
            <numerusform>Ausgelassen: %n Haltephasen</numerusform>
        </translation>
    </message>
    <message>
        <source>Take In Hold</source>
        <translation>Haltephase aufnehmen</translation>
    </message>
    <message>
        <source>Take In Holds</source>
        <translation>Haltephasen aufnehmen</translation>
    </message>
    <message>
        <source>taken out by hand</source>
        <translation>von Hand herausgenommen</translation>
    </message>
</context>
<context>
    <name>nss::gui::FitPanel</name>
    <message>
        <source> mm</source>
        <translation> mm</translation>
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
        <translation>Festes System</translation>
    </message>
    <message>
        <source>Constrained frame</source>
        <translation>Geführtes System</translation>
    </message>
    <message>
        <source>Position error</source>
        <translation>Positionsfehler</translation>
    </message>
    <message>
        <source>Rotation error</source>
        <translation>Rotationsfehler</translation>
    </message>
    <message>
        <source>Explained poses</source>
        <translation>Erklärte Posen</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Anpassen</translation>
    </message>
    <message>
        <source>Fit every candidate model to the relative poses and choose one (Ctrl+F)</source>
        <translation>Alle Kandidatenmodelle an die Relativposen anpassen und eines wählen (Strg+F)</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>DoF</source>
        <translation>FG</translation>
    </message>
    <message>
        <source>Explained</source>
        <translation>Erklärt</translation>
    </message>
    <message>
        <source>RMS mm</source>
        <translation>RMS mm</translation>
    </message>
    <message>
        <source>RMS °</source>
        <translation>RMS °</translation>
    </message>
    <message>
        <source>Skill loaded from a file: fit again to see the candidates.</source>
        <translation>Fertigkeit aus einer Datei geladen: erneut anpassen, um die Kandidaten zu sehen.</translation>
    </message>
    <message>
        <source>No model explains enough poses: raise the error limits or lower the explained share.</source>
        <translation>Kein Modell erklärt genug Posen: Fehlergrenzen erhöhen oder den erklärten Anteil senken.</translation>
    </message>
    <message>
        <source>%1 (%2 DoF): %3 of %4 poses within the limits</source>
        <translation>%1 (%2 FG): %3 von %4 Posen innerhalb der Grenzen</translation>
    </message>
</context>
<context>
    <name>nss::gui::MainWindow</name>
    <message>
        <source>Play or pause the take (Space)</source>
        <translation>Aufnahme abspielen oder anhalten (Leertaste)</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Anpassen</translation>
    </message>
    <message>
        <source>Constraints</source>
        <translation>Bedingungen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Selected %1</source>
        <translation>%1 ausgewählt</translation>
    </message>
    <message>
        <source>The fit failed: %1</source>
        <translation>Die Anpassung ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Fit cancelled</source>
        <translation>Anpassung abgebrochen</translation>
    </message>
    <message>
        <source>Open a Motive take (File ▸ Open, or drop it here) to begin</source>
        <translation>Zum Beginnen eine Motive-Aufnahme öffnen (Datei ▸ Öffnen, oder hierher ziehen)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;New Project</source>
        <translation>&amp;Neues Projekt</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save Project</source>
        <translation>Projekt &amp;speichern</translation>
    </message>
    <message>
        <source>Save Project &amp;As…</source>
        <translation>Projekt speichern &amp;unter…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Skill</source>
        <translation>&amp;Fertigkeit</translation>
    </message>
    <message>
        <source>&amp;Fit</source>
        <translation>&amp;Anpassen</translation>
    </message>
    <message>
        <source>&amp;Detect Demonstrations</source>
        <translation>Demonstrationen &amp;erkennen</translation>
    </message>
    <message>
        <source>Detect Demonstrations</source>
        <translation>Demonstrationen erkennen</translation>
    </message>
    <message>
        <source>&amp;Play</source>
        <translation>&amp;Abspielen</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About Nullspace Studio</source>
        <translation>Ü&amp;ber Nullspace Studio</translation>
    </message>
    <message>
        <source>About Nullspace Studio</source>
        <translation>Über Nullspace Studio</translation>
    </message>
    <message>
        <source>&lt;b&gt;Nullspace Studio %1&lt;/b&gt;&lt;p&gt;Learn robot skills from human demonstrations as geometric nullspaces.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Nullspace Studio %1&lt;/b&gt;&lt;p&gt;Roboterfertigkeiten aus menschlichen Demonstrationen als geometrische Nullräume lernen.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Haupt</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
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
        <translation>Fertigkeit öffnen</translation>
    </message>
    <message>
        <source>%1: not a take (.csv), object library or skill (.json), or project (.nssproj)</source>
        <translation>%1: weder Aufnahme (.csv), Objektbibliothek oder Fertigkeit (.json) noch Projekt (.nssproj)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <source>Projects (*.nssproj)</source>
        <translation>Projekte (*.nssproj)</translation>
    </message>
    <message>
        <source>There is no skill to export yet: fit one first.</source>
        <translation>Es gibt noch keine Fertigkeit zum Exportieren: zuerst eine anpassen.</translation>
    </message>
    <message>
        <source>Skills (*.json)</source>
        <translation>Fertigkeiten (*.json)</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them?</source>
        <translation>Das Projekt hat ungespeicherte Änderungen. Speichern?</translation>
    </message>
    <message>
        <source>Open a take first.</source>
        <translation>Zuerst eine Aufnahme öffnen.</translation>
    </message>
    <message>
        <source>Choose the fixed and constrained frames first (%1).</source>
        <translation>Zuerst das feste und das geführte System wählen (%1).</translation>
    </message>
    <message>
        <source>Fitting…</source>
        <translation>Anpassung läuft…</translation>
    </message>
    <message>
        <source>Fit Skill</source>
        <translation>Fertigkeit anpassen</translation>
    </message>
    <message>
        <source>Fitted %1 (%2 DoF) to %3 poses</source>
        <translation>%1 (%2 FG) an %3 Posen angepasst</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Recover work</source>
        <translation>Arbeit wiederherstellen</translation>
    </message>
    <message>
        <source>Nullspace Studio did not close properly last time. Recover the autosaved project?</source>
        <translation>Nullspace Studio wurde zuletzt nicht ordnungsgemäß beendet. Das automatisch gespeicherte Projekt wiederherstellen?</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>%1 wird gelesen…</translation>
    </message>
    <message>
        <source>Loading cancelled</source>
        <translation>Laden abgebrochen</translation>
    </message>
    <message>
        <source>Opened %1; not restored: %2</source>
        <translation>%1 geöffnet; nicht wiederhergestellt: %2</translation>
    </message>
    <message>
        <source>%1 (and %2 more: see the Robot panel)</source>
        <translation>%1 (und %2 weitere: siehe Roboter-Bereich)</translation>
    </message>
    <message>
        <source>Demonstrations</source>
        <translation>Demonstrationen</translation>
    </message>
    <message>
        <source>Rigid Body from Markers</source>
        <translation>Starrkörper aus Markern</translation>
    </message>
    <message>
        <source>Name of the rigid body:</source>
        <translation>Name des Starrkörpers:</translation>
    </message>
    <message>
        <source>Nullspace Studio files (*.nssproj *.csv *.c3d *.json);;Projects (*.nssproj);;Takes (*.csv *.c3d);;Object libraries and skills (*.json);;All files (*)</source>
        <translation>Nullspace-Studio-Dateien (*.nssproj *.csv *.c3d *.json);;Projekte (*.nssproj);;Aufnahmen (*.csv *.c3d);;Objektbibliotheken und Fertigkeiten (*.json);;Alle Dateien (*)</translation>
    </message>
    <message numerus="yes">
        <source>Rigid body %1 built from %n marker(s), saved in %2</source>
        <translation>
            <numerusform>Starrkörper %1 aus %n Marker gebildet, gespeichert in %2</numerusform>
            <numerusform>Starrkörper %1 aus %n Markern gebildet, gespeichert in %2</numerusform>
        </translation>
    </message>
    <message>
        <source>Open Take</source>
        <translation>Aufnahme öffnen</translation>
    </message>
    <message>
        <source>%1 is a second take. Add it to this project (the fit pools the demonstrations of both), or open it alone in a new project?</source>
        <translation>%1 ist eine zweite Aufnahme. Zum Projekt hinzufügen (die Anpassung fasst die Demonstrationen beider zusammen) oder allein in einem neuen Projekt öffnen?</translation>
    </message>
    <message>
        <source>Add to Project</source>
        <translation>Zum Projekt hinzufügen</translation>
    </message>
    <message>
        <source>Open Alone</source>
        <translation>Allein öffnen</translation>
    </message>
    <message>
        <source>Reset &amp;Layout</source>
        <translation>&amp;Anordnung zurücksetzen</translation>
    </message>
    <message>
        <source>The docks are back where they start</source>
        <translation>Die Bereiche stehen wieder wie am Anfang</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportieren</translation>
    </message>
    <message>
        <source>&amp;Skill (SKILL.json)…</source>
        <translation>&amp;Fertigkeit (SKILL.json)…</translation>
    </message>
    <message>
        <source>&amp;URDF Joints…</source>
        <translation>&amp;URDF-Gelenke…</translation>
    </message>
    <message>
        <source>&amp;Task Space Region (TSR)…</source>
        <translation>&amp;Task Space Region (TSR)…</translation>
    </message>
    <message>
        <source>&amp;MoveIt Constraints…</source>
        <translation>&amp;MoveIt-Bedingungen…</translation>
    </message>
    <message>
        <source>URDF (*.urdf)</source>
        <translation>URDF (*.urdf)</translation>
    </message>
    <message>
        <source>Task Space Regions (*.json)</source>
        <translation>Task Space Regions (*.json)</translation>
    </message>
    <message>
        <source>MoveIt constraints (*.yaml)</source>
        <translation>MoveIt-Bedingungen (*.yaml)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>1 joint, exact</source>
        <translation>1 Gelenk, exakt</translation>
    </message>
    <message>
        <source>%1 joints, exact</source>
        <translation>%1 Gelenke, exakt</translation>
    </message>
    <message>
        <source>exact</source>
        <translation>exakt</translation>
    </message>
    <message>
        <source>an outer approximation: its poses lie within %1 mm and %2° of the skill</source>
        <translation>eine äußere Näherung: ihre Posen liegen höchstens %1 mm und %2° von der Fertigkeit entfernt</translation>
    </message>
    <message>
        <source>Exported %1 (%2)</source>
        <translation>%1 exportiert (%2)</translation>
    </message>
    <message>
        <source>&amp;Show</source>
        <translation>&amp;Zeigen</translation>
    </message>
    <message>
        <source>&amp;Floor</source>
        <translation>&amp;Boden</translation>
    </message>
    <message>
        <source>&amp;Trails</source>
        <translation>&amp;Spuren</translation>
    </message>
    <message>
        <source>&amp;Bodies and Objects</source>
        <translation>&amp;Körper und Objekte</translation>
    </message>
    <message>
        <source>&amp;Labels</source>
        <translation>&amp;Beschriftungen</translation>
    </message>
    <message>
        <source>&amp;Nullspace</source>
        <translation>&amp;Nullraum</translation>
    </message>
    <message>
        <source>&amp;Demonstrated and Sampled Poses</source>
        <translation>&amp;Demonstrierte und gezogene Posen</translation>
    </message>
    <message>
        <source>Constraint &amp;Handles</source>
        <translation>&amp;Griffe der Bedingungen</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>&amp;Roboter</translation>
    </message>
    <message numerus="yes">
        <source>Marker %1: %n marker(s) selected (Shift+click adds one; three or more make a rigid body: Edit ▸ Make Rigid Body from Markers)</source>
        <translation>
            <numerusform>Marker %1: %n Marker ausgewählt (Umschalt+Klick fügt einen hinzu; drei oder mehr ergeben einen starren Körper: Bearbeiten ▸ Starren Körper aus Markern bilden)</numerusform>
            <numerusform>Marker %1: %n Marker ausgewählt (Umschalt+Klick fügt einen hinzu; drei oder mehr ergeben einen starren Körper: Bearbeiten ▸ Starren Körper aus Markern bilden)</numerusform>
        </translation>
    </message>
    <message>
        <source>Make Rigid &amp;Body from Markers…</source>
        <translation>Starren &amp;Körper aus Markern bilden…</translation>
    </message>
    <message>
        <source>Select three or more markers in the 3D view (Shift+click) or the Takes panel</source>
        <translation>Drei oder mehr Marker in der 3D-Ansicht (Umschalt+Klick) oder unter „Aufnahmen und Objekte“ auswählen</translation>
    </message>
    <message>
        <source>Takes</source>
        <translation>Aufnahmen</translation>
    </message>
    <message>
        <source>Nullspace Studio did not close properly last time. Recover the unsaved changes to %1?</source>
        <translation>Nullspace Studio wurde zuletzt nicht ordnungsgemäß beendet. Die ungespeicherten Änderungen an %1 wiederherstellen?</translation>
    </message>
    <message>
        <source>Recovered the unsaved project</source>
        <translation>Das ungespeicherte Projekt wurde wiederhergestellt</translation>
    </message>
    <message>
        <source>Recovered the unsaved changes to %1</source>
        <translation>Die ungespeicherten Änderungen an %1 wurden wiederhergestellt</translation>
    </message>
    <message>
        <source>&amp;Home: Frame Everything</source>
        <translation>&amp;Start: alles einpassen</translation>
    </message>
    <message>
        <source>&amp;Look at Hand and Object</source>
        <translation>&amp;Hand und Objekt ansehen</translation>
    </message>
    <message>
        <source>Re-fit</source>
        <translation>Neu anpassen</translation>
    </message>
    <message>
        <source>The new fit has no place for your edits of:
%1

Replace them with the fit&apos;s constraints, or keep the skill as you edited it?</source>
        <translation>Die neue Anpassung hat keinen Platz für Ihre Änderungen an:
%1

Durch die Bedingungen der Anpassung ersetzen oder die Fertigkeit so behalten, wie Sie sie bearbeitet haben?</translation>
    </message>
    <message>
        <source>Replace</source>
        <translation>Ersetzen</translation>
    </message>
    <message>
        <source>Keep My Edits</source>
        <translation>Meine Änderungen behalten</translation>
    </message>
    <message>
        <source>The fit was for an earlier state of the project and was dropped: fit again.</source>
        <translation>Die Anpassung galt einem früheren Stand des Projekts und wurde verworfen: erneut anpassen.</translation>
    </message>
    <message numerus="yes">
        <source>Kept the skill as edited: the new fit has no place for %n edit(s).</source>
        <translation>
            <numerusform>Fertigkeit wie bearbeitet behalten: die neue Anpassung hat keinen Platz für %n Änderung.</numerusform>
            <numerusform>Fertigkeit wie bearbeitet behalten: die neue Anpassung hat keinen Platz für %n Änderungen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Change Thresholds</source>
        <translation>Schwellwerte ändern</translation>
    </message>
    <message numerus="yes">
        <source>; %n edited constraint(s) kept</source>
        <translation>
            <numerusform>; %n bearbeitete Bedingung behalten</numerusform>
            <numerusform>; %n bearbeitete Bedingungen behalten</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>; %n edit(s) replaced by the fit</source>
        <translation>
            <numerusform>; %n Änderung durch die Anpassung ersetzt</numerusform>
            <numerusform>; %n Änderungen durch die Anpassung ersetzt</numerusform>
        </translation>
    </message>
    <message>
        <source>Save the Object Library</source>
        <translation>Objektbibliothek speichern</translation>
    </message>
    <message>
        <source>Object libraries (*.json)</source>
        <translation>Objektbibliotheken (*.json)</translation>
    </message>
    <message>
        <source>Choose where to save the object library for %1 first.</source>
        <translation>Zuerst wählen, wo die Objektbibliothek für %1 gespeichert wird.</translation>
    </message>
    <message>
        <source>&amp;Reach Map</source>
        <translation>&amp;Reichweitenkarte</translation>
    </message>
    <message>
        <source>Colour the nullspace by what the robot shown reaches, judged again after every edit</source>
        <translation>Den Nullraum danach färben, was der gezeigte Roboter erreicht, nach jeder Änderung neu beurteilt</translation>
    </message>
    <message>
        <source>Cannot compare with %1: %2</source>
        <translation>Vergleich mit %1 nicht möglich: %2</translation>
    </message>
    <message>
        <source>Comparing %1 with %2: the same skill and obstacles, one camera</source>
        <translation>Vergleich von %1 mit %2: dieselbe Fertigkeit und Hindernisse, eine Kamera</translation>
    </message>
    <message>
        <source>%1: reaches %2 of the skill&apos;s %3 poses</source>
        <translation>%1: erreicht %2 der %3 Posen der Fertigkeit</translation>
    </message>
    <message>
        <source>Suggest Placement needs a skill and a robot beside its object</source>
        <translation>Aufstellung vorschlagen braucht eine Fertigkeit und einen Roboter neben ihrem Objekt</translation>
    </message>
    <message>
        <source>Searching for where the robot reaches the skill best…</source>
        <translation>Suche, wo der Roboter die Fertigkeit am besten erreicht…</translation>
    </message>
    <message>
        <source>Suggest Placement could not search: the robot changed</source>
        <translation>Aufstellung vorschlagen konnte nicht suchen: der Roboter hat sich geändert</translation>
    </message>
    <message>
        <source>Suggest Placement: the robot moved while searching; search again</source>
        <translation>Aufstellung vorschlagen: der Roboter wurde während der Suche bewegt; erneut suchen</translation>
    </message>
    <message>
        <source>The robot already stands where it reaches the skill best (%1 of the poses)</source>
        <translation>Der Roboter steht schon dort, wo er die Fertigkeit am besten erreicht (%1 der Posen)</translation>
    </message>
    <message>
        <source>Suggested Placement</source>
        <translation>Vorgeschlagene Aufstellung</translation>
    </message>
    <message>
        <source>Robot moved to where it reaches %1 of the skill&apos;s poses (%2 placements tried; Undo puts it back). Or leave the robot and move the object by %3 mm, %4 mm in the robot&apos;s x, y and turn it by %5°</source>
        <translation>Roboter dorthin versetzt, wo er %1 der Posen der Fertigkeit erreicht (%2 Aufstellungen versucht; Rückgängig stellt ihn zurück). Oder den Roboter lassen und das Objekt um %3 mm, %4 mm in x, y des Roboters verschieben und um %5° drehen</translation>
    </message>
</context>
<context>
    <name>nss::gui::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>The language changes when Nullspace Studio starts again.</source>
        <translation>Die Sprache ändert sich beim nächsten Start von Nullspace Studio.</translation>
    </message>
</context>
<context>
    <name>nss::gui::ReachLegend</name>
    <message>
        <source>Reach map colours</source>
        <translation>Farben der Reichweitenkarte</translation>
    </message>
    <message>
        <source>reached</source>
        <translation>erreicht</translation>
    </message>
    <message>
        <source>out of reach</source>
        <translation>außer Reichweite</translation>
    </message>
    <message>
        <source>joint limits</source>
        <translation>Gelenkgrenzen</translation>
    </message>
    <message>
        <source>collision</source>
        <translation>Kollision</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>%1 of %2 poses judged</source>
        <translation>%1 von %2 Posen beurteilt</translation>
    </message>
    <message>
        <source>%1 poses</source>
        <translation>%1 Posen</translation>
    </message>
    <message>
        <source>Reach map (%1, %2): %3</source>
        <translation>Reichweitenkarte (%1, %2): %3</translation>
    </message>
    <message>
        <source>Reach: %1 of %2 poses judged</source>
        <translation>Reichweite: %1 von %2 Posen beurteilt</translation>
    </message>
    <message>
        <source>Reach: %1 poses</source>
        <translation>Reichweite: %1 Posen</translation>
    </message>
</context>
<context>
    <name>nss::gui::ResidualLegend</name>
    <message>
        <source>Residual colours</source>
        <translation>Residuenfarben</translation>
    </message>
    <message>
        <source>Demonstrated poses: green on the nullspace, red at %1 mm / %2° from it or more</source>
        <translation>Demonstrierte Posen: grün auf dem Nullraum, rot ab %1 mm / %2° Abstand</translation>
    </message>
    <message>
        <source>on the set</source>
        <translation>auf der Menge</translation>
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
        <translation>Die Ansicht des zweiten Roboters</translation>
    </message>
    <message>
        <source>%1: judging the reach…</source>
        <translation>%1: Reichweite wird beurteilt…</translation>
    </message>
    <message>
        <source>%1: reaches %2 of the skill&apos;s %3 poses</source>
        <translation>%1: erreicht %2 der %3 Posen der Fertigkeit</translation>
    </message>
</context>
<context>
    <name>nss::gui::RobotPanel</name>
    <message>
        <source>No robot</source>
        <translation>Kein Roboter</translation>
    </message>
    <message>
        <source>Place Beside Object</source>
        <translation>Neben das Objekt stellen</translation>
    </message>
    <message>
        <source>Put the robot where the skill&apos;s fixed object stands in its workspace</source>
        <translation>Den Roboter so aufstellen, dass das feste Objekt der Fertigkeit in seinem Arbeitsraum steht</translation>
    </message>
    <message>
        <source>Sample and Solve</source>
        <translation>Abtasten und lösen</translation>
    </message>
    <message>
        <source>Sample poses from the skill where the fixed object is now and solve each for the robot</source>
        <translation>Posen der Fertigkeit dort abtasten, wo das feste Objekt jetzt steht, und jede für den Roboter lösen</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>Posen</translation>
    </message>
    <message>
        <source>Solving…</source>
        <translation>Wird gelöst…</translation>
    </message>
    <message>
        <source>Choose a robot to preview the skill on it.</source>
        <translation>Einen Roboter wählen, um die Fertigkeit auf ihm zu zeigen.</translation>
    </message>
    <message>
        <source>Fit a skill whose fixed body is tracked at this frame to solve it.</source>
        <translation>Eine Fertigkeit anpassen, deren fester Körper in diesem Bild verfolgt wird, um sie zu lösen.</translation>
    </message>
    <message>
        <source>Ready: sample and solve the skill&apos;s poses.</source>
        <translation>Bereit: die Posen der Fertigkeit abtasten und lösen.</translation>
    </message>
    <message>
        <source>solved</source>
        <translation>gelöst</translation>
    </message>
    <message>
        <source>not solved: %1</source>
        <translation>nicht gelöst: %1</translation>
    </message>
    <message>
        <source>Open Task…</source>
        <translation>Aufgabe öffnen…</translation>
    </message>
    <message>
        <source>Open a task sequence (the tea making: skills in order on a robot) and play its steps</source>
        <translation>Eine Aufgabenfolge öffnen (das Teekochen: Fertigkeiten nacheinander auf einem Roboter) und ihre Schritte abspielen</translation>
    </message>
    <message>
        <source>Open Task</source>
        <translation>Aufgabe öffnen</translation>
    </message>
    <message>
        <source>Task sequences (*.json)</source>
        <translation>Aufgabenfolgen (*.json)</translation>
    </message>
    <message>
        <source>Solving the task&apos;s %1 steps…</source>
        <translation>Die %1 Schritte der Aufgabe werden gelöst…</translation>
    </message>
    <message>
        <source>Task: %1 of %2 steps solved. Step %3, %4: %5</source>
        <translation>Aufgabe: %1 von %2 Schritten gelöst. Schritt %3, %4: %5</translation>
    </message>
    <message>
        <source>Load URDF…</source>
        <translation>URDF laden…</translation>
    </message>
    <message>
        <source>Load URDF</source>
        <translation>URDF laden</translation>
    </message>
    <message>
        <source>Robot descriptions (*.urdf)</source>
        <translation>Roboterbeschreibungen (*.urdf)</translation>
    </message>
    <message>
        <source>Add Obstacle</source>
        <translation>Hindernis hinzufügen</translation>
    </message>
    <message>
        <source>Put a box between the robot and the object; drag it in the 3D view and the pose re-solves around it inside the skill&apos;s nullspace</source>
        <translation>Stellt einen Quader zwischen Roboter und Objekt; ziehen Sie ihn in der 3D-Ansicht, und die Pose wird um ihn herum im Nullraum der Fertigkeit neu gelöst</translation>
    </message>
    <message>
        <source>Remove Obstacles</source>
        <translation>Hindernisse entfernen</translation>
    </message>
    <message>
        <source>Drag the obstacle in the 3D view: the pose re-solves around it</source>
        <translation>Ziehen Sie das Hindernis in der 3D-Ansicht: die Pose wird um es herum neu gelöst</translation>
    </message>
    <message>
        <source>the robot preview (view.robot): %1</source>
        <translation>die Roboter-Vorschau (view.robot): %1</translation>
    </message>
    <message>
        <source>The meshes of package %1 were not found (not under ROS_PACKAGE_PATH, AMENT_PREFIX_PATH or the URDF&apos;s folders). Choose the folder that holds the package?</source>
        <translation>Die Netze des Pakets %1 wurden nicht gefunden (weder unter ROS_PACKAGE_PATH noch AMENT_PREFIX_PATH noch in den Ordnern der URDF). Den Ordner wählen, der das Paket enthält?</translation>
    </message>
    <message>
        <source>Folder holding package %1</source>
        <translation>Ordner mit dem Paket %1</translation>
    </message>
    <message>
        <source>Not loaded as described:</source>
        <translation>Nicht wie beschrieben geladen:</translation>
    </message>
    <message>
        <source> (%1 by the nullspace search)</source>
        <translation> (%1 durch die Nullraum-Suche)</translation>
    </message>
    <message>
        <source>Solved %1 of %2%3. Pose %4: %5</source>
        <translation>%1 von %2 gelöst%3. Pose %4: %5</translation>
    </message>
    <message>
        <source>solved by the nullspace search</source>
        <translation>durch die Nullraum-Suche gelöst</translation>
    </message>
    <message>
        <source>Task %1: %2</source>
        <translation>Aufgabe %1: %2</translation>
    </message>
    <message>
        <source>The link the tool is on (the hand): names like a tool or a hand come first</source>
        <translation>Das Glied, an dem das Werkzeug sitzt (die Hand): Namen wie Werkzeug oder Hand zuerst</translation>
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
        <translation>Rollen</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>Nicken</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>Gieren</translation>
    </message>
    <message>
        <source>Tool offset along the tip link&apos;s %1 axis, in mm</source>
        <translation>Werkzeugversatz entlang der %1-Achse des Endglieds, in mm</translation>
    </message>
    <message>
        <source>Tool turn: %1 in degrees (about the tip link&apos;s %2 axis, applied in URDF&apos;s roll-pitch-yaw order)</source>
        <translation>Werkzeugdrehung: %1 in Grad (um die %2-Achse des Endglieds, in der Roll-Nick-Gier-Reihenfolge von URDF)</translation>
    </message>
    <message>
        <source>Tool link</source>
        <translation>Werkzeugglied</translation>
    </message>
    <message>
        <source>Offset (mm)</source>
        <translation>Versatz (mm)</translation>
    </message>
    <message>
        <source>Turn (°)</source>
        <translation>Drehung (°)</translation>
    </message>
    <message>
        <source>Tool on %1: solve again to see the skill with it.</source>
        <translation>Werkzeug an %1: erneut lösen, um die Fertigkeit damit zu sehen.</translation>
    </message>
    <message>
        <source>Tip link (the hand; its offset and turn are set in the panel):</source>
        <translation>Endglied (die Hand; Versatz und Drehung werden im Bereich eingestellt):</translation>
    </message>
    <message>
        <source>Suggest Placement</source>
        <translation>Aufstellung vorschlagen</translation>
    </message>
    <message>
        <source>Move the robot to where it reaches the most of the skill&apos;s poses around the object (searched over 60 × 60 cm and every heading; Undo puts it back)</source>
        <translation>Den Roboter dorthin stellen, wo er die meisten Posen der Fertigkeit um das Objekt erreicht (gesucht über 60 × 60 cm und jede Ausrichtung; Rückgängig stellt ihn zurück)</translation>
    </message>
    <message>
        <source>Show a second robot beside this one, in a second view with the same camera, each with its reach map</source>
        <translation>Einen zweiten Roboter neben diesem zeigen, in einer zweiten Ansicht mit derselben Kamera, jeder mit seiner Reichweitenkarte</translation>
    </message>
    <message>
        <source>Reach</source>
        <translation>Reichweite</translation>
    </message>
    <message>
        <source>Compare with</source>
        <translation>Vergleichen mit</translation>
    </message>
    <message>
        <source>No comparison</source>
        <translation>Kein Vergleich</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>%1 of %2 poses judged so far</source>
        <translation>bisher %1 von %2 Posen beurteilt</translation>
    </message>
    <message>
        <source>%1 poses</source>
        <translation>%1 Posen</translation>
    </message>
    <message>
        <source>Reach: %1 of %2</source>
        <translation>Reichweite: %1 von %2</translation>
    </message>
    <message>
        <source>Most of the poses not reached: %1</source>
        <translation>Die meisten nicht erreichten Posen: %1</translation>
    </message>
</context>
<context>
    <name>nss::gui::TakesPanel</name>
    <message>
        <source>Item</source>
        <translation>Element</translation>
    </message>
    <message>
        <source>Tracked</source>
        <translation>Verfolgt</translation>
    </message>
    <message>
        <source>%1 frames, %2 Hz</source>
        <translation>%1 Bilder, %2 Hz</translation>
    </message>
    <message numerus="yes">
        <source>%n marker(s)</source>
        <translation>
            <numerusform>%n Marker</numerusform>
            <numerusform>%n Marker</numerusform>
        </translation>
    </message>
    <message>
        <source>objects</source>
        <translation>Objekte</translation>
    </message>
    <message>
        <source>  (built from markers)</source>
        <translation>  (aus Markern gebildet)</translation>
    </message>
    <message>
        <source>  (built from markers, in place of the file&apos;s)</source>
        <translation>  (aus Markern gebildet, statt dem der Datei)</translation>
    </message>
    <message numerus="yes">
        <source>Make a Rigid Body of %n Marker(s)…</source>
        <translation>
            <numerusform>Starrkörper aus %n Marker bilden…</numerusform>
            <numerusform>Starrkörper aus %n Markern bilden…</numerusform>
        </translation>
    </message>
    <message>
        <source>Select three or more markers (Ctrl+click)</source>
        <translation>Drei oder mehr Marker wählen (Strg+Klick)</translation>
    </message>
</context>
<context>
    <name>nss::gui::TimelineWidget</name>
    <message>
        <source>Open a take to see its timeline</source>
        <translation>Eine Aufnahme öffnen, um ihre Zeitleiste zu sehen</translation>
    </message>
    <message numerus="yes">
        <source>frame %1 · %2 s · %n demonstration(s)</source>
        <translation>
            <numerusform>Bild %1 · %2 s · %n Demonstration</numerusform>
            <numerusform>Bild %1 · %2 s · %n Demonstrationen</numerusform>
        </translation>
    </message>
    <message>
        <source>Adjust Demonstration</source>
        <translation>Demonstration anpassen</translation>
    </message>
    <message>
        <source>Add Demonstration</source>
        <translation>Demonstration hinzufügen</translation>
    </message>
    <message>
        <source>Remove Demonstration</source>
        <translation>Demonstration entfernen</translation>
    </message>
    <message>
        <source>Add Demonstration Here</source>
        <translation>Demonstration hier hinzufügen</translation>
    </message>
    <message>
        <source>demonstration %1: frames %2-%3 (%4 s)</source>
        <translation>Demonstration %1: Bilder %2-%3 (%4 s)</translation>
    </message>
    <message>
        <source>Click or drag to scrub (arrows, Page Up/Down, Home/End step); drag a demonstration&apos;s edge to adjust it; right-click to add or remove one</source>
        <translation>Klicken oder ziehen zum Spulen (Pfeile, Bild auf/ab, Pos1/Ende springen); Rand einer Demonstration ziehen zum Anpassen; Rechtsklick zum Hinzufügen oder Entfernen</translation>
    </message>
    <message>
        <source>%1, as short as a hold may be (%2 s)</source>
        <translation>%1, so kurz wie eine Haltephase sein darf (%2 s)</translation>
    </message>
</context>
<context>
    <name>nss::gui::ViewDrag</name>
    <message>
        <source>The hand follows inside the skill&apos;s nullspace</source>
        <translation>Die Hand folgt im Nullraum der Fertigkeit</translation>
    </message>
    <message>
        <source>Cannot follow: %1</source>
        <translation>Kann nicht folgen: %1</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Abgelehnt: %1</translation>
    </message>
    <message>
        <source>The pose re-solves around %1 inside the skill&apos;s nullspace</source>
        <translation>Die Pose wird um %1 herum im Nullraum der Fertigkeit neu gelöst</translation>
    </message>
    <message>
        <source>Blocked: %1</source>
        <translation>Blockiert: %1</translation>
    </message>
    <message>
        <source>lower end</source>
        <translation>unteres Ende</translation>
    </message>
    <message>
        <source>upper end</source>
        <translation>oberes Ende</translation>
    </message>
    <message>
        <source>value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>%1, %2: %3 (drag to change)</source>
        <translation>%1, %2: %3 (zum Ändern ziehen)</translation>
    </message>
    <message>
        <source>%1 (drag over the floor: the pose re-solves around it)</source>
        <translation>%1 (über den Boden ziehen: die Pose wird um es herum neu gelöst)</translation>
    </message>
    <message>
        <source>%1 (click to select)</source>
        <translation>%1 (zum Auswählen klicken)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Marker %1</source>
        <translation>Marker %1</translation>
    </message>
</context>
</TS>
