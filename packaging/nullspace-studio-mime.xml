<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-nullspace-studio-project">
    <comment>Nullspace Studio project</comment>
    <comment xml:lang="de">Nullspace-Studio-Projekt</comment>
    <comment xml:lang="zh_CN">Nullspace Studio 项目</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.nssproj"/>
  </mime-type>
  <mime-type type="application/x-nullspace-studio-skill">
    <comment>Nullspace Studio skill</comment>
    <comment xml:lang="de">Nullspace-Studio-Fertigkeit</comment>
    <comment xml:lang="zh_CN">Nullspace Studio 技能</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.skill.json" weight="60"/>
  </mime-type>
</mime-info>
