<?xml version="1.0" encoding="UTF-8" standalone="no" ?>
<package format="1" xmlns="https://wiki.freecad.org/Package_Metadata">
  <name>tsep</name>
  <description>Exact separability of assemblies by translations: can the parts be taken apart, in which order, and what blocks what (removability, disassembly plans, animation, exploded views).</description>
  <version>0.1.0</version>
  <date>2026-12-22</date>
  <maintainer email="tsep@localhost">tsep developers</maintainer>
  <license file="../LICENSE">GPL-3.0-or-later</license>
  <icon>freecad/tsep/resources/icons/workbench.svg</icon>
  <content>
    <workbench>
      <classname>TsepWorkbench</classname>
      <subdirectory>./</subdirectory>
      <freecadmin>0.20.0</freecadmin>
      <pythonmin>3.8.0</pythonmin>
      <tag>assembly</tag>
      <tag>disassembly</tag>
      <tag>analysis</tag>
    </workbench>
  </content>
</package>
