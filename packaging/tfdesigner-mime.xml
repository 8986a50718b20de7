<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-tfdesigner-session">
    <comment>TF Designer session</comment>
    <comment xml:lang="pt_BR">Sessão do TF Designer</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.tfds"/>
  </mime-type>
</mime-info>
