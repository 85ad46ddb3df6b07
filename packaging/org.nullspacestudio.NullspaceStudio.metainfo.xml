<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.nullspacestudio.NullspaceStudio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>Nullspace Studio</name>
  <summary>Learn robot skills from human demonstrations as geometric nullspaces</summary>
  <description>
    <p>
      Nullspace Studio reads motion-capture takes (OptiTrack Motive CSV) and CAD objects, fits the
      set of relative poses a demonstrated skill allows (its geometric nullspace), turns it into
      geometric constraints an operator can read and edit, and solves the skill for a robot arm or
      the iCub.
    </p>
    <p>Features:</p>
    <ul>
      <li>Model selection over translation × rotation manifolds and coupled subgroup models</li>
      <li>Inferred constraints (coincident, concentric, parallel, distance, angle) with undo</li>
      <li>3D view of the demonstrations, objects, fitted nullspaces and robot poses</li>
      <li>Headless commands for batch processing and scripting</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.nullspacestudio.NullspaceStudio.desktop</launchable>
  <screenshots>
    <screenshot type="default">
      <caption>A grasp fitted from a demonstration: the nullspace around the cup</caption>
      <image>https://nullspace-studio.org/screenshots/main-window.png</image>
    </screenshot>
  </screenshots>
  <url type="homepage">https://nullspace-studio.org</url>
  <developer id="org.nullspacestudio">
    <name>Nullspace Studio</name>
  </developer>
  <provides>
    <binary>nullspace-studio</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-15">
      <description>
        <p>First release: fitting, constraints, the editor, robot preview and shared control.</p>
      </description>
    </release>
  </releases>
</component>
