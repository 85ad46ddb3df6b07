<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>nss::gui::CandidatePlot</name>
    <message numerus="yes">
        <source>%n candidate(s), by DoF</source>
        <translation>
            <numerusform>%n candidate, by DoF</numerusform>
            <numerusform>%n candidates, by DoF</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nss::gui::ConstraintPanel</name>
    <message numerus="yes">
        <source>Nullspace: %1, %n DoF</source>
        <translation>
            <numerusform>Nullspace: %1, %n DoF</numerusform>
            <numerusform>Nullspace: %1, %n DoF</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nss::gui::MainWindow</name>
    <message numerus="yes">
        <source>Rigid body %1 built from %n marker(s), saved in %2</source>
        <translation>
            <numerusform>Rigid body %1 built from %n marker, saved in %2</numerusform>
            <numerusform>Rigid body %1 built from %n markers, saved in %2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Marker %1: %n marker(s) selected (Shift+click adds one; three or more make a rigid body: Edit ▸ Make Rigid Body from Markers)</source>
        <translation>
            <numerusform>Marker %1: %n marker selected (Shift+click adds one; three or more make a rigid body: Edit ▸ Make Rigid Body from Markers)</numerusform>
            <numerusform>Marker %1: %n markers selected (Shift+click adds one; three or more make a rigid body: Edit ▸ Make Rigid Body from Markers)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nss::gui::TakesPanel</name>
    <message numerus="yes">
        <source>%n marker(s)</source>
        <translation>
            <numerusform>%n marker</numerusform>
            <numerusform>%n markers</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Make a Rigid Body of %n Marker(s)…</source>
        <translation>
            <numerusform>Make a Rigid Body of %n Marker…</numerusform>
            <numerusform>Make a Rigid Body of %n Markers…</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nss::gui::TimelineWidget</name>
    <message numerus="yes">
        <source>frame %1 · %2 s · %n demonstration(s)</source>
        <translation>
            <numerusform>frame %1 · %2 s · %n demonstration</numerusform>
            <numerusform>frame %1 · %2 s · %n demonstrations</numerusform>
        </translation>
    </message>
</context>
</TS>
