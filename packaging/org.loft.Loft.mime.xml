<?xml version="1.0" encoding="UTF-8"?>
<!-- File types Loft opens (shared-mime-info). .loft is Loft's own XML design format
     (docs/design-format.md); .ork is OpenRocket's design, plain XML, gzip or ZIP. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-loft">
    <comment>Loft rocket design</comment>
    <sub-class-of type="application/xml"/>
    <root-XML namespaceURI="" localName="loft"/>
    <glob pattern="*.loft"/>
    <icon name="org.loft.Loft"/>
  </mime-type>
  <mime-type type="application/x-openrocket">
    <comment>OpenRocket rocket design</comment>
    <glob pattern="*.ork"/>
  </mime-type>
</mime-info>
