<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- The Ascent scenario file: strict JSON, so a sub-class of application/json. The format has no signature
     that tells it from other JSON, so the type is given by the double suffix alone, never by content. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-ascent-scenario+json">
    <comment>Ascent rocket scenario</comment>
    <comment xml:lang="cs">Scénář rakety pro Ascent</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.ascent.json"/>
  </mime-type>
</mime-info>
