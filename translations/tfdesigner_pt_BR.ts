<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="pt_BR">
<context>
    <name>StrokeMask</name>
    <message>
        <source>The strokes were painted on a %1 x %2 x %3 grid; this volume is %4 x %5 x %6.</source>
        <translation>Os traços foram pintados numa grade de %1 x %2 x %3; este volume é %4 x %5 x %6.</translation>
    </message>
    <message>
        <source>The strokes&apos; data is damaged (%1 bytes for %2 voxels).</source>
        <translation>Os dados dos traços estão danificados (%1 bytes para %2 voxels).</translation>
    </message>
    <message>
        <source>The mask is %1 x %2 x %3; the volume is %4 x %5 x %6. Masks must be on the volume&apos;s grid.</source>
        <translation>A máscara é %1 x %2 x %3; o volume é %4 x %5 x %6. As máscaras devem estar na grade do volume.</translation>
    </message>
</context>
<context>
    <name>Volume</name>
    <message>
        <source>%1: the sub-volume %2..%3, %4..%5, %6..%7 does not lie inside its %8 x %9 x %10 voxels.</source>
        <translation>%1: o subvolume %2..%3, %4..%5, %6..%7 não está dentro dos seus %8 x %9 x %10 voxels.</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Design transfer functions for direct volume rendering.</source>
        <translation>Projete funções de transferência para visualização volumétrica direta.</translation>
    </message>
    <message>
        <source>Volume, DICOM folder or session (.tfds) to open (several volumes: one multi-field volume); the sample when omitted.</source>
        <translation>Volume, pasta DICOM ou sessão (.tfds) a abrir (vários volumes: um volume de vários campos); a amostra quando omitido.</translation>
    </message>
    <message>
        <source>Save a picture of the window to &lt;file&gt; once the volume is shown, then quit (exit status 3 when the view cannot draw the transfer function).</source>
        <translation>Salva uma imagem da janela em &lt;file&gt; assim que o volume for exibido e sai (código de saída 3 quando a vista não consegue desenhar a função de transferência).</translation>
    </message>
    <message>
        <source>Load plugins from &lt;folder&gt; only (repeatable) instead of the bundled, TFDESIGNER_PLUGIN_PATH and user folders.</source>
        <translation>Carrega plugins apenas de &lt;folder&gt; (repetível) em vez dos incluídos, de TFDESIGNER_PLUGIN_PATH e das pastas do usuário.</translation>
    </message>
    <message>
        <source>With --screenshot: write the memory account (Help &gt; Memory) and the peak resident size to &lt;file&gt; as JSON before quitting.</source>
        <translation>Com --screenshot: grava a contabilidade de memória (Ajuda &gt; Memória) e o pico de memória residente em &lt;file&gt; como JSON antes de sair.</translation>
    </message>
</context>
<context>
    <name>tfd</name>
    <message>
        <source>its %1 axis reads derived data of another grid</source>
        <translation>seu eixo %1 lê dados derivados de outra grade</translation>
    </message>
    <message>
        <source>its %1 axis reads field %2, which the volume does not have</source>
        <translation>seu eixo %1 lê o campo %2, que o volume não tem</translation>
    </message>
    <message>
        <source>its %1 axis has an empty range</source>
        <translation>seu eixo %1 tem um intervalo vazio</translation>
    </message>
</context>
<context>
    <name>tfd::BoundaryPalette</name>
    <message>
        <source>Random colours</source>
        <translation>Cores aleatórias</translation>
    </message>
    <message>
        <source>Tissue colours</source>
        <translation>Cores de tecido</translation>
    </message>
</context>
<context>
    <name>tfd::Classification</name>
    <message>
        <source>1D table</source>
        <translation>tabela 1D</translation>
    </message>
    <message>
        <source>2D table</source>
        <translation>tabela 2D</translation>
    </message>
    <message>
        <source>coordinate lookup</source>
        <translation>consulta por coordenadas</translation>
    </message>
    <message>
        <source>per-voxel colours</source>
        <translation>cores por voxel</translation>
    </message>
    <message>
        <source>refused</source>
        <translation>recusada</translation>
    </message>
    <message>
        <source>the volume has no field</source>
        <translation>o volume não tem campo</translation>
    </message>
    <message>
        <source>its table has fewer than two entries</source>
        <translation>sua tabela tem menos de duas entradas</translation>
    </message>
    <message>
        <source>its %1 x %2 table holds %3 entries</source>
        <translation>sua tabela %1 x %2 contém %3 entradas</translation>
    </message>
    <message>
        <source>its per-voxel coordinates do not fit the volume (three 16-bit components per voxel are needed)</source>
        <translation>suas coordenadas por voxel não cabem no volume (são necessárias três componentes de 16 bits por voxel)</translation>
    </message>
    <message>
        <source>its lookup texture holds %1 texels for resolution %2</source>
        <translation>sua textura de consulta contém %1 texels para a resolução %2</translation>
    </message>
    <message>
        <source>its per-voxel colours do not cover the volume</source>
        <translation>suas cores por voxel não cobrem o volume</translation>
    </message>
    <message>
        <source>label map</source>
        <translation>mapa de rótulos</translation>
    </message>
    <message>
        <source>its labels are not on the volume&apos;s grid</source>
        <translation>seus rótulos não estão na grade do volume</translation>
    </message>
    <message>
        <source>its label tables hold %1 entries, not %2 rows of %3</source>
        <translation>suas tabelas de rótulos contêm %1 entradas, não %2 linhas de %3</translation>
    </message>
</context>
<context>
    <name>tfd::Commands</name>
    <message>
        <source>Save to history</source>
        <translation>Salvar no histórico</translation>
    </message>
    <message>
        <source>Delete history branch</source>
        <translation>Excluir ramo do histórico</translation>
    </message>
    <message>
        <source>Select saved transfer function</source>
        <translation>Selecionar função de transferência salva</translation>
    </message>
</context>
<context>
    <name>tfd::DerivedData</name>
    <message>
        <source>its grid is not the volume&apos;s</source>
        <translation>sua grade não é a do volume</translation>
    </message>
    <message>
        <source>derived data &quot;%1&quot;: %2</source>
        <translation>dados derivados &quot;%1&quot;: %2</translation>
    </message>
</context>
<context>
    <name>tfd::DerivedField</name>
    <message>
        <source>a derived field without three dimensions</source>
        <translation>um campo derivado sem três dimensões</translation>
    </message>
    <message>
        <source>a derived field with %1 components (1 to 4)</source>
        <translation>um campo derivado com %1 componentes (1 a 4)</translation>
    </message>
    <message>
        <source>a derived field of unknown storage &quot;%1&quot;</source>
        <translation>um campo derivado de armazenamento desconhecido &quot;%1&quot;</translation>
    </message>
    <message>
        <source>a derived field holding %1 bytes where its layout needs %2</source>
        <translation>um campo derivado com %1 bytes onde seu formato precisa de %2</translation>
    </message>
</context>
<context>
    <name>tfd::Document</name>
    <message>
        <source>Restore saved transfer function</source>
        <translation>Restaurar função de transferência salva</translation>
    </message>
    <message>
        <source>No volume is open.</source>
        <translation>Nenhum volume está aberto.</translation>
    </message>
    <message>
        <source>field %1</source>
        <translation>campo %1</translation>
    </message>
    <message>
        <source>Work on %1</source>
        <translation>Trabalhar em %1</translation>
    </message>
</context>
<context>
    <name>tfd::HistoryTree</name>
    <message>
        <source>History node %1 has a missing or repeated id.</source>
        <translation>O nó %1 do histórico tem identificador ausente ou repetido.</translation>
    </message>
    <message>
        <source>History node %1 names parent %2, which is not before it.</source>
        <translation>O nó %1 do histórico indica o pai %2, que não aparece antes dele.</translation>
    </message>
    <message>
        <source>History node %1: %2</source>
        <translation>Nó %1 do histórico: %2</translation>
    </message>
</context>
<context>
    <name>tfd::HostContext</name>
    <message numerus="yes">
        <source>Rendering %n thumbnail(s)</source>
        <translation>
            <numerusform>Renderizando %n miniatura</numerusform>
            <numerusform>Renderizando %n miniaturas</numerusform>
        </translation>
    </message>
    <message>
        <source>Preparing the transfer function</source>
        <translation>Preparando a função de transferência</translation>
    </message>
</context>
<context>
    <name>tfd::JobRunner</name>
    <message>
        <source>unknown error</source>
        <translation>erro desconhecido</translation>
    </message>
</context>
<context>
    <name>tfd::MapCoordinates</name>
    <message>
        <source>map coordinates (%1)</source>
        <translation>coordenadas no mapa (%1)</translation>
    </message>
    <message>
        <source>map coordinates need three 16-bit components per voxel</source>
        <translation>as coordenadas no mapa precisam de três componentes de 16 bits por voxel</translation>
    </message>
    <message>
        <source>map coordinates of unknown topology &quot;%1&quot;</source>
        <translation>coordenadas no mapa de topologia desconhecida &quot;%1&quot;</translation>
    </message>
</context>
<context>
    <name>tfd::MemoryAccount</name>
    <message>
        <source>field &quot;%1&quot; (%2)</source>
        <translation>campo &quot;%1&quot; (%2)</translation>
    </message>
    <message>
        <source>field &quot;%1&quot;: normalised 16-bit copy</source>
        <translation>campo &quot;%1&quot;: cópia normalizada de 16 bits</translation>
    </message>
    <message>
        <source>derived: %1</source>
        <translation>derivado: %1</translation>
    </message>
    <message>
        <source>  %1 MiB  %2%3</source>
        <translation>  %1 MiB  %2%3</translation>
    </message>
    <message>
        <source> (texture)</source>
        <translation> (textura)</translation>
    </message>
    <message>
        <source>  %1 MiB  accounted for (%2 MiB in textures)</source>
        <translation>  %1 MiB  contabilizados (%2 MiB em texturas)</translation>
    </message>
    <message>
        <source>  process: %1 MiB resident, %2 MiB at the peak</source>
        <translation>  processo: %1 MiB residentes, %2 MiB no pico</translation>
    </message>
</context>
<context>
    <name>tfd::Movie</name>
    <message>
        <source>A movie needs a volume.</source>
        <translation>Um filme precisa de um volume.</translation>
    </message>
    <message>
        <source>A movie has 1 to 100000 frames (asked: %1).</source>
        <translation>Um filme tem de 1 a 100000 quadros (pedido: %1).</translation>
    </message>
    <message>
        <source>A walk through the history needs saved nodes; the history is empty.</source>
        <translation>Um passeio pelo histórico precisa de nós salvos; o histórico está vazio.</translation>
    </message>
    <message>
        <source>A movie needs a transfer function.</source>
        <translation>Um filme precisa de uma função de transferência.</translation>
    </message>
    <message>
        <source>Cancelled: %1 was not written.</source>
        <translation>Cancelado: %1 não foi gravado.</translation>
    </message>
</context>
<context>
    <name>tfd::MovieWriter</name>
    <message>
        <source>%1: the encoder failed (%2).</source>
        <translation>%1: o codificador falhou (%2).</translation>
    </message>
    <message>
        <source>%1: cannot be written (%2).</source>
        <translation>%1: não pode ser gravado (%2).</translation>
    </message>
    <message>
        <source>%1: a movie is .mp4 (H.264), .webm (VP9), or PNG frames (a folder, or a name with %04d).</source>
        <translation>%1: um filme é .mp4 (H.264), .webm (VP9) ou quadros PNG (uma pasta, ou um nome com %04d).</translation>
    </message>
    <message>
        <source>%1: a movie needs at least 2 x 2 pixels and 1 to 240 frames per second.</source>
        <translation>%1: um filme precisa de pelo menos 2 x 2 pixels e de 1 a 240 quadros por segundo.</translation>
    </message>
    <message>
        <source>%1: the folder cannot be made.</source>
        <translation>%1: a pasta não pode ser criada.</translation>
    </message>
    <message>
        <source>%1: this FFmpeg has no %2 encoder.</source>
        <translation>%1: este FFmpeg não tem o codificador %2.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: out of memory for the frame buffers.</source>
        <translation>%1: memória insuficiente para os buffers de quadro.</translation>
    </message>
    <message>
        <source>%1: cannot be written.</source>
        <translation>%1: não pode ser gravado.</translation>
    </message>
    <message>
        <source>%1: the movie is not open.</source>
        <translation>%1: o filme não está aberto.</translation>
    </message>
    <message>
        <source>%1: out of memory for a frame.</source>
        <translation>%1: memória insuficiente para um quadro.</translation>
    </message>
    <message>
        <source>%1: the encoder refused a frame (%2).</source>
        <translation>%1: o codificador recusou um quadro (%2).</translation>
    </message>
    <message>
        <source>%1: cannot be finished (%2).</source>
        <translation>%1: não pode ser finalizado (%2).</translation>
    </message>
</context>
<context>
    <name>tfd::Mpr</name>
    <message>
        <source>Axial</source>
        <translation>Axial</translation>
    </message>
    <message>
        <source>Coronal</source>
        <translation>Coronal</translation>
    </message>
    <message>
        <source>Sagittal</source>
        <translation>Sagital</translation>
    </message>
</context>
<context>
    <name>tfd::ParaViewExport</name>
    <message>
        <source>%1: cannot be written (%2).</source>
        <translation>%1: não pode ser gravado (%2).</translation>
    </message>
    <message>
        <source>Export to ParaView needs a volume and a transfer function.</source>
        <translation>Exportar para o ParaView precisa de um volume e de uma função de transferência.</translation>
    </message>
    <message>
        <source>ParaView&apos;s volume representation takes a 1D transfer function; this one is of kind &quot;%1&quot; (design a 1D TF, or save this one as TF Designer .json).</source>
        <translation>A representação de volume do ParaView aceita uma função de transferência 1D; esta é do tipo &quot;%1&quot; (projete uma FT 1D, ou salve esta como .json do TF Designer).</translation>
    </message>
    <message>
        <source>%1: the folder cannot be made.</source>
        <translation>%1: a pasta não pode ser criada.</translation>
    </message>
    <message>
        <source>ParaView cannot read %1 directly: the volume is written as volume.vti</source>
        <translation>o ParaView não lê %1 diretamente: o volume é gravado como volume.vti</translation>
    </message>
    <message>
        <source>the full resolution: volume.vti is the reduced copy (every %1^3 block averaged); give the script --data FILE for the original</source>
        <translation>a resolução completa: volume.vti é a cópia reduzida (cada bloco de %1^3 em média); passe --data ARQUIVO ao script para o original</translation>
    </message>
    <message>
        <source>the TF applies to field &quot;%1&quot;</source>
        <translation>a FT se aplica ao campo &quot;%1&quot;</translation>
    </message>
    <message>
        <source>the direction matrix is written, and ParaView applies it; the camera is set in the grid&apos;s axes</source>
        <translation>a matriz de direção é gravada e o ParaView a aplica; a câmera é definida nos eixos da grade</translation>
    </message>
    <message>
        <source>the projection (%1): ParaView 5.11&apos;s volume representation composites; the script draws it composited</source>
        <translation>a projeção (%1): a representação de volume do ParaView 5.11 faz composição; o script a desenha por composição</translation>
    </message>
    <message>
        <source>the crop box, set on the data&apos;s bounds in ParaView&apos;s frame (the grid is turned there)</source>
        <translation>a caixa de recorte, definida sobre os limites dos dados no referencial do ParaView (a grade está girada lá)</translation>
    </message>
    <message>
        <source>the crop box scooped out: ParaView&apos;s volume representation keeps a box&apos;s inside only</source>
        <translation>a caixa de recorte retirada: a representação de volume do ParaView só mantém o interior de uma caixa</translation>
    </message>
    <message>
        <source>the clipping planes: ParaView&apos;s volume representation has none</source>
        <translation>os planos de corte: a representação de volume do ParaView não tem nenhum</translation>
    </message>
    <message>
        <source>ambient occlusion: ParaView 5.11&apos;s volume representation has none</source>
        <translation>a oclusão ambiente: a representação de volume do ParaView 5.11 não a tem</translation>
    </message>
    <message>
        <source>TF Designer&apos;s shadows exactly: VTK&apos;s volumetric scattering (GlobalIlluminationReach 0.5) stands in, and shadows every light, not only the key light</source>
        <translation>as sombras do TF Designer exatamente: o espalhamento volumétrico do VTK (GlobalIlluminationReach 0.5) as substitui, e sombreia todas as luzes, não só a principal</translation>
    </message>
</context>
<context>
    <name>tfd::PluginContext</name>
    <message>
        <source>%1: this host does not read or write label maps.</source>
        <translation>%1: este hospedeiro não lê nem grava mapas de rótulos.</translation>
    </message>
</context>
<context>
    <name>tfd::PluginManager</name>
    <message>
        <source>not a Qt plugin (no plugin metadata found)</source>
        <translation>não é um plugin Qt (nenhum metadado de plugin encontrado)</translation>
    </message>
    <message>
        <source>built for plugin interface version %1, but this application provides %2</source>
        <translation>compilado para a versão %1 da interface de plugins, mas este aplicativo oferece a %2</translation>
    </message>
    <message>
        <source>wrong interface id &quot;%1&quot; (expected &quot;%2&quot;)</source>
        <translation>identificador de interface errado &quot;%1&quot; (esperado &quot;%2&quot;)</translation>
    </message>
    <message>
        <source>metadata has a missing or malformed &quot;id&quot; (&quot;%1&quot;)</source>
        <translation>metadados com &quot;id&quot; ausente ou malformado (&quot;%1&quot;)</translation>
    </message>
    <message>
        <source>metadata has no &quot;name&quot;</source>
        <translation>metadados sem &quot;name&quot;</translation>
    </message>
    <message>
        <source>metadata has a missing or malformed &quot;version&quot; (&quot;%1&quot;)</source>
        <translation>metadados com &quot;version&quot; ausente ou malformado (&quot;%1&quot;)</translation>
    </message>
    <message>
        <source>metadata has a missing or malformed &quot;compatVersion&quot; (&quot;%1&quot;)</source>
        <translation>metadados com &quot;compatVersion&quot; ausente ou malformado (&quot;%1&quot;)</translation>
    </message>
    <message>
        <source>&quot;compatVersion&quot; %1 is newer than &quot;version&quot; %2</source>
        <translation>&quot;compatVersion&quot; %1 é mais recente que &quot;version&quot; %2</translation>
    </message>
    <message>
        <source>duplicate plugin id &quot;%1&quot; (already loaded from %2)</source>
        <translation>identificador de plugin duplicado &quot;%1&quot; (já carregado de %2)</translation>
    </message>
    <message>
        <source>cannot be loaded: %1</source>
        <translation>não pode ser carregado: %1</translation>
    </message>
    <message>
        <source>its root object does not implement the TF Designer plugin interface</source>
        <translation>seu objeto raiz não implementa a interface de plugins do TF Designer</translation>
    </message>
    <message>
        <source>initialization failed: %1</source>
        <translation>falha na inicialização: %1</translation>
    </message>
    <message>
        <source>initialization failed with an unknown exception</source>
        <translation>falha na inicialização com uma exceção desconhecida</translation>
    </message>
    <message>
        <source>metadata has a malformed dependency (&quot;%1&quot; version &quot;%2&quot;): each needs an &quot;id&quot; and a &quot;version&quot;</source>
        <translation>os metadados têm uma dependência malformada (&quot;%1&quot; versão &quot;%2&quot;): cada uma precisa de &quot;id&quot; e &quot;version&quot;</translation>
    </message>
    <message>
        <source>metadata &quot;kinds&quot; holds an empty name</source>
        <translation>os metadados &quot;kinds&quot; contêm um nome vazio</translation>
    </message>
    <message>
        <source>needs the plugin &quot;%1&quot; (version %2), which is not installed</source>
        <translation>precisa do plugin &quot;%1&quot; (versão %2), que não está instalado</translation>
    </message>
    <message>
        <source>needs the plugin &quot;%1&quot; version %2; version %3 is installed (compatible back to %4)</source>
        <translation>precisa do plugin &quot;%1&quot; versão %2; a versão %3 está instalada (compatível até a %4)</translation>
    </message>
    <message>
        <source>needs the plugin &quot;%1&quot;, which failed to load: %2</source>
        <translation>precisa do plugin &quot;%1&quot;, que não pôde ser carregado: %2</translation>
    </message>
    <message>
        <source>its dependencies form a cycle (it needs %1, which need it in turn)</source>
        <translation>suas dependências formam um ciclo (ele precisa de %1, que por sua vez precisam dele)</translation>
    </message>
    <message>
        <source>&quot;%1&quot; (%2, %3)</source>
        <translation>&quot;%1&quot; (%2, %3)</translation>
    </message>
    <message>
        <source>The transfer function kind &quot;%1&quot; is provided by the plugin %2, which failed to load: %3</source>
        <translation>O tipo de função de transferência &quot;%1&quot; é fornecido pelo plugin %2, que não pôde ser carregado: %3</translation>
    </message>
    <message>
        <source>The transfer function kind &quot;%1&quot; is declared by the plugin %2, which is loaded but did not register it.</source>
        <translation>O tipo de função de transferência &quot;%1&quot; é declarado pelo plugin %2, que está carregado mas não o registrou.</translation>
    </message>
    <message>
        <source>The transfer function kind &quot;%1&quot; is provided by no plugin found in %2.</source>
        <translation>O tipo de função de transferência &quot;%1&quot; não é fornecido por nenhum plugin encontrado em %2.</translation>
    </message>
</context>
<context>
    <name>tfd::Session</name>
    <message>
        <source>%1: cannot be written (%2).</source>
        <translation>%1: não pode ser gravado (%2).</translation>
    </message>
    <message>
        <source>%1: saving failed (%2); the previous file is unchanged.</source>
        <translation>%1: falha ao salvar (%2); o arquivo anterior não foi alterado.</translation>
    </message>
    <message>
        <source>%1: cannot be opened (%2).</source>
        <translation>%1: não pode ser aberto (%2).</translation>
    </message>
    <message>
        <source>%1: not a TF Designer session (%2 at byte %3).</source>
        <translation>%1: não é uma sessão do TF Designer (%2 no byte %3).</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>not a TF Designer session file.</source>
        <translation>não é um arquivo de sessão do TF Designer.</translation>
    </message>
    <message>
        <source>the session has no valid format version.</source>
        <translation>a sessão não tem uma versão de formato válida.</translation>
    </message>
    <message>
        <source>the session was written by a newer TF Designer (format %1; this version reads up to %2).</source>
        <translation>a sessão foi gravada por um TF Designer mais recente (formato %1; esta versão lê até o %2).</translation>
    </message>
    <message>
        <source>its transfer function is broken: %1</source>
        <translation>sua função de transferência está corrompida: %1</translation>
    </message>
    <message>
        <source>its history tree is broken: %1</source>
        <translation>sua árvore de histórico está corrompida: %1</translation>
    </message>
    <message>
        <source>the session cannot be applied: %1</source>
        <translation>a sessão não pode ser aplicada: %1</translation>
    </message>
    <message>
        <source>its volume crop is not six voxel indices.</source>
        <translation>seu recorte de volume não são seis índices de voxel.</translation>
    </message>
    <message>
        <source>the open volume is cropped differently from the session&apos;s: open %1 again first.</source>
        <translation>o volume aberto está recortado de outro modo que o da sessão: abra %1 de novo primeiro.</translation>
    </message>
    <message>
        <source>its volume crop does not fit %1 (%2 x %3 x %4 voxels).</source>
        <translation>seu recorte de volume não cabe em %1 (%2 x %3 x %4 voxels).</translation>
    </message>
    <message>
        <source>Crop to box</source>
        <translation>Recortar à caixa</translation>
    </message>
</context>
<context>
    <name>tfd::SlicerVolumeProperty</name>
    <message>
        <source>Slicer volume property: %1</source>
        <translation>Propriedade de volume do Slicer: %1</translation>
    </message>
    <message>
        <source>expected 9 lines, found %1.</source>
        <translation>esperadas 9 linhas, encontradas %1.</translation>
    </message>
    <message>
        <source>line 7 (scalar opacity) must be a count and value, opacity pairs.</source>
        <translation>a linha 7 (opacidade escalar) deve ter uma contagem e pares valor, opacidade.</translation>
    </message>
    <message>
        <source>line 8 (gradient opacity) must be a count and pairs.</source>
        <translation>a linha 8 (opacidade do gradiente) deve ter uma contagem e pares.</translation>
    </message>
    <message>
        <source>line 9 (colour) must be a count and value, r, g, b groups.</source>
        <translation>a linha 9 (cor) deve ter uma contagem e grupos valor, r, g, b.</translation>
    </message>
    <message>
        <source>Slicer volume property JSON: not valid JSON (%1 at byte %2).</source>
        <translation>JSON de propriedade de volume do Slicer: JSON inválido (%1 no byte %2).</translation>
    </message>
    <message>
        <source>Slicer volume property JSON: no scalarOpacity or rgbTransferFunction points.</source>
        <translation>JSON de propriedade de volume do Slicer: sem pontos scalarOpacity ou rgbTransferFunction.</translation>
    </message>
</context>
<context>
    <name>tfd::TextureVolume</name>
    <message>
        <source>The volume (%1 x %2 x %3) exceeds the GPU&apos;s limits; it is shown downsampled to %4 x %5 x %6. Measurements and the CPU renderer use the full data.</source>
        <translation>O volume (%1 x %2 x %3) excede os limites da GPU; ele é exibido reduzido para %4 x %5 x %6. As medições e o renderizador de CPU usam os dados completos.</translation>
    </message>
</context>
<context>
    <name>tfd::TfFormats</name>
    <message>
        <source>ParaView colour map: &quot;RGBPoints&quot; must hold x, r, g, b groups.</source>
        <translation>Mapa de cores do ParaView: &quot;RGBPoints&quot; deve conter grupos x, r, g, b.</translation>
    </message>
    <message>
        <source>ParaView colour map: &quot;Points&quot; must hold x, alpha, midpoint, sharpness groups.</source>
        <translation>Mapa de cores do ParaView: &quot;Points&quot; deve conter grupos x, alfa, ponto médio, nitidez.</translation>
    </message>
    <message>
        <source>ImageVis3D 1D TF: %1</source>
        <translation>FT 1D do ImageVis3D: %1</translation>
    </message>
    <message>
        <source>the first number must be the entry count, from 2 to %1.</source>
        <translation>o primeiro número deve ser a quantidade de entradas, de 2 a %1.</translation>
    </message>
    <message>
        <source>the file ends before its %1 entries.</source>
        <translation>o arquivo termina antes de suas %1 entradas.</translation>
    </message>
    <message>
        <source>Voreen TF: %1 (line %2).</source>
        <translation>FT do Voreen: %1 (linha %2).</translation>
    </message>
    <message>
        <source>Voreen TF: no keys.</source>
        <translation>FT do Voreen: nenhuma chave.</translation>
    </message>
    <message>
        <source>TF Designer (*.json)</source>
        <translation>TF Designer (*.json)</translation>
    </message>
    <message>
        <source>ParaView colour map (*.pv.json *.json)</source>
        <translation>Mapa de cores do ParaView (*.pv.json *.json)</translation>
    </message>
    <message>
        <source>ImageVis3D (*.1dt)</source>
        <translation>ImageVis3D (*.1dt)</translation>
    </message>
    <message>
        <source>Voreen (*.tfi)</source>
        <translation>Voreen (*.tfi)</translation>
    </message>
    <message>
        <source>not valid JSON (%1 at byte %2).</source>
        <translation>JSON inválido (%1 no byte %2).</translation>
    </message>
    <message>
        <source>%1: cannot be opened (%2).</source>
        <translation>%1: não pode ser aberto (%2).</translation>
    </message>
    <message>
        <source>%1: %2 bytes is too large for a transfer function.</source>
        <translation>%1: %2 bytes é grande demais para uma função de transferência.</translation>
    </message>
    <message>
        <source>%1: cannot be written (%2).</source>
        <translation>%1: não pode ser gravado (%2).</translation>
    </message>
    <message>
        <source>All transfer functions (%1)</source>
        <translation>Todas as funções de transferência (%1)</translation>
    </message>
    <message>
        <source>%1 (%2): %3</source>
        <translation>%1 (%2): %3</translation>
    </message>
    <message>
        <source>%1 points over [%2, %3]</source>
        <translation>%1 pontos sobre [%2, %3]</translation>
    </message>
    <message>
        <source>kind %1</source>
        <translation>tipo %1</translation>
    </message>
    <message>
        <source>ParaView colour maps: the file holds no map with &quot;RGBPoints&quot;.</source>
        <translation>Mapas de cores do ParaView: o arquivo não contém nenhum mapa com &quot;RGBPoints&quot;.</translation>
    </message>
    <message>
        <source>ParaView colour maps: no map named &quot;%1&quot; (the file has: %2).</source>
        <translation>Mapas de cores do ParaView: nenhum mapa chamado &quot;%1&quot; (o arquivo tem: %2).</translation>
    </message>
    <message>
        <source>ParaView colour map: unknown &quot;ColorSpace&quot; &quot;%1&quot; (RGB, HSV, Lab, Diverging or Step).</source>
        <translation>Mapa de cores do ParaView: &quot;ColorSpace&quot; &quot;%1&quot; desconhecido (RGB, HSV, Lab, Diverging ou Step).</translation>
    </message>
    <message>
        <source>ParaView colour map: a point is not a finite number.</source>
        <translation>Mapa de cores do ParaView: um ponto não é um número finito.</translation>
    </message>
    <message>
        <source>Inviwo TF: the document is &lt;%1&gt;, not &lt;InviwoWorkspace&gt;.</source>
        <translation>FT do Inviwo: o documento é &lt;%1&gt;, não &lt;InviwoWorkspace&gt;.</translation>
    </message>
    <message>
        <source>Inviwo TF: %1 (line %2).</source>
        <translation>FT do Inviwo: %1 (linha %2).</translation>
    </message>
    <message>
        <source>Inviwo TF: no points.</source>
        <translation>FT do Inviwo: nenhum ponto.</translation>
    </message>
    <message>
        <source>Inviwo (*.itf)</source>
        <translation>Inviwo (*.itf)</translation>
    </message>
    <message>
        <source>which field it colours (field %1): the file applies to the first field</source>
        <translation>qual campo ela colore (campo %1): o arquivo se aplica ao primeiro campo</translation>
    </message>
    <message>
        <source>the lookup table size (%1 entries)</source>
        <translation>o tamanho da tabela de consulta (%1 entradas)</translation>
    </message>
    <message>
        <source>the control points: the file holds a table, one entry per data unit up to 4096, without data units</source>
        <translation>os pontos de controle: o arquivo guarda uma tabela, uma entrada por unidade de dado até 4096, sem unidades</translation>
    </message>
    <message>
        <source>precision: colours and opacities are stored in steps of 1/255</source>
        <translation>precisão: cores e opacidades são guardadas em passos de 1/255</translation>
    </message>
    <message>
        <source>the data units: positions are stored as fractions of [%1, %2]</source>
        <translation>as unidades dos dados: as posições são guardadas como frações de [%1, %2]</translation>
    </message>
    <message>
        <source>the kind &quot;%1&quot;: it is written as its 1D table (%2 points)</source>
        <translation>o tipo &quot;%1&quot;: é gravado como sua tabela 1D (%2 pontos)</translation>
    </message>
    <message>
        <source>%1: unknown transfer function format (use %2).</source>
        <translation>%1: formato de função de transferência desconhecido (use %2).</translation>
    </message>
    <message>
        <source>%1: unknown format &quot;%2&quot; (%3).</source>
        <translation>%1: formato desconhecido &quot;%2&quot; (%3).</translation>
    </message>
    <message>
        <source>the %1 format is written only.</source>
        <translation>o formato %1 é apenas de gravação.</translation>
    </message>
    <message>
        <source>the %1 format is read only.</source>
        <translation>o formato %1 é apenas de leitura.</translation>
    </message>
    <message>
        <source>the %1 format holds transfer functions of kind &quot;%2&quot;; this one is of kind &quot;%3&quot;.</source>
        <translation>o formato %1 contém funções de transferência do tipo &quot;%2&quot;; esta é do tipo &quot;%3&quot;.</translation>
    </message>
    <message>
        <source>unknown format &quot;%1&quot; (%2).</source>
        <translation>formato desconhecido &quot;%1&quot; (%2).</translation>
    </message>
    <message>
        <source>the transfer function kind &quot;%1&quot; is provided by a plugin that is not loaded.</source>
        <translation>o tipo de função de transferência &quot;%1&quot; é fornecido por um plugin que não está carregado.</translation>
    </message>
    <message>
        <source>only one-dimensional transfer functions can be written for other tools; this one is of kind &quot;%1&quot; (save it as TF Designer .json).</source>
        <translation>apenas funções de transferência unidimensionais podem ser gravadas para outras ferramentas; esta é do tipo &quot;%1&quot; (salve-a como .json do TF Designer).</translation>
    </message>
    <message>
        <source>3D Slicer volume property (*.vp)</source>
        <translation>Propriedade de volume do 3D Slicer (*.vp)</translation>
    </message>
    <message>
        <source>3D Slicer volume property JSON (*.vp.json)</source>
        <translation>Propriedade de volume do 3D Slicer em JSON (*.vp.json)</translation>
    </message>
</context>
<context>
    <name>tfd::TfPreset</name>
    <message>
        <source>CT: overview (tissue veil, vessels, bone)</source>
        <translation>TC: visão geral (véu de tecido, vasos, osso)</translation>
    </message>
    <message>
        <source>CT: bone</source>
        <translation>TC: osso</translation>
    </message>
    <message>
        <source>CT: soft tissue</source>
        <translation>TC: tecido mole</translation>
    </message>
    <message>
        <source>CT: skin</source>
        <translation>TC: pele</translation>
    </message>
    <message>
        <source>CT: lung</source>
        <translation>TC: pulmão</translation>
    </message>
    <message>
        <source>CT: angiography (contrast vessels)</source>
        <translation>TC: angiografia (vasos contrastados)</translation>
    </message>
    <message>
        <source>MR: default ramp</source>
        <translation>RM: rampa padrão</translation>
    </message>
    <message>
        <source>MR: bright structures</source>
        <translation>RM: estruturas brilhantes</translation>
    </message>
    <message>
        <source>MR: angiography (bright vessels)</source>
        <translation>RM: angiografia (vasos brilhantes)</translation>
    </message>
    <message>
        <source>Any: ramp over the range</source>
        <translation>Qualquer: rampa sobre o intervalo</translation>
    </message>
    <message>
        <source>Data window: %1 (centre %2, width %3)</source>
        <translation>Janela dos dados: %1 (centro %2, largura %3)</translation>
    </message>
</context>
<context>
    <name>tfd::TransferFunction</name>
    <message>
        <source>Unknown transfer function kind &quot;%1&quot;.</source>
        <translation>Tipo de função de transferência desconhecido &quot;%1&quot;.</translation>
    </message>
    <message>
        <source>The transfer function kind &quot;%1&quot; is provided by a plugin that is not loaded: it is kept unchanged (and saved back as it is), but cannot be shown or edited.</source>
        <translation>O tipo de função de transferência &quot;%1&quot; é fornecido por um plugin que não está carregado: ela é mantida inalterada (e salva de volta como está), mas não pode ser exibida nem editada.</translation>
    </message>
    <message>
        <source>Transfer function kind &quot;%1&quot;: %2.</source>
        <translation>Tipo de função de transferência &quot;%1&quot;: %2.</translation>
    </message>
    <message>
        <source>Transfer function kind &quot;%1&quot;: %2</source>
        <translation>Tipo de função de transferência &quot;%1&quot;: %2</translation>
    </message>
</context>
<context>
    <name>tfd::TransferFunction1D</name>
    <message>
        <source>Not a 1D transfer function (kind &quot;%1&quot;).</source>
        <translation>Não é uma função de transferência 1D (tipo &quot;%1&quot;).</translation>
    </message>
    <message>
        <source>The transfer function&apos;s &quot;range&quot; must be two numbers.</source>
        <translation>O &quot;range&quot; da função de transferência deve ter dois números.</translation>
    </message>
    <message>
        <source>The transfer function&apos;s range [%1, %2] is not valid.</source>
        <translation>O intervalo [%1, %2] da função de transferência não é válido.</translation>
    </message>
    <message>
        <source>The table size %1 is outside [%2, %3].</source>
        <translation>O tamanho de tabela %1 está fora de [%2, %3].</translation>
    </message>
    <message>
        <source>Control point %1 must be [value, r, g, b, a].</source>
        <translation>O ponto de controle %1 deve ser [valor, r, g, b, a].</translation>
    </message>
    <message>
        <source>Control point %1 holds a value that is not a number.</source>
        <translation>O ponto de controle %1 contém um valor que não é um número.</translation>
    </message>
</context>
<context>
    <name>tfd::UnknownTransferFunction</name>
    <message>
        <source>no loaded plugin provides this kind, so it cannot be drawn (it is kept unchanged).</source>
        <translation>nenhum plugin carregado fornece este tipo, então ela não pode ser desenhada (é mantida inalterada).</translation>
    </message>
</context>
<context>
    <name>tfd::Volume</name>
    <message>
        <source>Invalid volume dimensions %1 x %2 x %3: every dimension must be positive.</source>
        <translation>Dimensões de volume inválidas %1 x %2 x %3: todas as dimensões devem ser positivas.</translation>
    </message>
    <message>
        <source>Volume dimensions %1 x %2 x %3 exceed the supported maximum of %4 voxels.</source>
        <translation>As dimensões de volume %1 x %2 x %3 excedem o máximo suportado de %4 voxels.</translation>
    </message>
    <message>
        <source>Invalid voxel spacing %1 x %2 x %3: spacing must be positive and finite.</source>
        <translation>Espaçamento de voxel inválido %1 x %2 x %3: o espaçamento deve ser positivo e finito.</translation>
    </message>
    <message>
        <source>%1 cannot be read as %2: the sizes differ.</source>
        <translation>%1 não pode ser lido como %2: os tamanhos diferem.</translation>
    </message>
    <message>
        <source>A field of %1 voxels does not fit a grid of %2.</source>
        <translation>Um campo de %1 voxels não cabe numa grade de %2.</translation>
    </message>
    <message>
        <source>Cropped to voxels %1-%2 x %3-%4 x %5-%6 of %7 x %8 x %9.</source>
        <translation>Recortado aos voxels %1-%2 x %3-%4 x %5-%6 de %7 x %8 x %9.</translation>
    </message>
</context>
<context>
    <name>tfd::VolumeIO</name>
    <message>
        <source>The sample size &quot;%1&quot; must be a whole number from 8 to 1024.</source>
        <translation>O tamanho da amostra &quot;%1&quot; deve ser um número inteiro de 8 a 1024.</translation>
    </message>
    <message>
        <source>%1: no such file or folder.</source>
        <translation>%1: arquivo ou pasta inexistente.</translation>
    </message>
    <message>
        <source>%1: the file cannot be read (permission denied).</source>
        <translation>%1: o arquivo não pode ser lido (permissão negada).</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: not enough memory to hold the volume.</source>
        <translation>%1: memória insuficiente para o volume.</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>NRRD (*.nrrd *.nhdr)</source>
        <translation>NRRD (*.nrrd *.nhdr)</translation>
    </message>
    <message>
        <source>MetaImage (*.mha *.mhd)</source>
        <translation>MetaImage (*.mha *.mhd)</translation>
    </message>
    <message>
        <source>No files given for a multi-field volume.</source>
        <translation>Nenhum arquivo dado para um volume de vários campos.</translation>
    </message>
    <message>
        <source>%1 fields</source>
        <translation>%1 campos</translation>
    </message>
    <message>
        <source>%1 is %2 voxels, but %3 is %4: the fields of one volume must share a grid.</source>
        <translation>%1 tem %2 voxels, mas %3 tem %4: os campos de um volume devem compartilhar a grade.</translation>
    </message>
    <message>
        <source>%1 has another voxel spacing than %2; the first file&apos;s geometry is used.</source>
        <translation>%1 tem outro espaçamento de voxel que %2; usa-se a geometria do primeiro arquivo.</translation>
    </message>
    <message>
        <source>%1: there is no series %2 (the scan found %3).</source>
        <translation>%1: não há série %2 (a varredura encontrou %3).</translation>
    </message>
    <message>
        <source>%1: the file is empty (0 bytes).</source>
        <translation>%1: o arquivo está vazio (0 bytes).</translation>
    </message>
    <message>
        <source>series %1: %2</source>
        <translation>série %1: %2</translation>
    </message>
    <message>
        <source>%1: no files in it.</source>
        <translation>%1: não contém arquivos.</translation>
    </message>
    <message>
        <source>%1: no DICOM series that can be opened (%2 files skipped). %3</source>
        <translation>%1: nenhuma série DICOM que possa ser aberta (%2 arquivos ignorados). %3</translation>
    </message>
    <message>
        <source>%1 series found; opened series %2 (the largest). Choose another in the DICOM browser or with --series.</source>
        <translation>%1 séries encontradas; aberta a série %2 (a maior). Escolha outra no navegador DICOM ou com --series.</translation>
    </message>
    <message>
        <source>%1 files skipped (see tfdesigner-cli info).</source>
        <translation>%1 arquivos ignorados (veja tfdesigner-cli info).</translation>
    </message>
    <message>
        <source>%1: a raw file whose name does not give its dimensions and type (e.g. name_256x256x128_uint8.raw); open it with the raw dialog or give --raw WxHxD:TYPE.</source>
        <translation>%1: um arquivo bruto cujo nome não informa dimensões e tipo (p.ex. nome_256x256x128_uint8.raw); abra-o pelo diálogo de dados brutos ou dê --raw LxAxP:TIPO.</translation>
    </message>
    <message>
        <source>DICOM (*.dcm *.ima DICOMDIR *)</source>
        <translation>DICOM (*.dcm *.ima DICOMDIR *)</translation>
    </message>
    <message>
        <source>NIfTI (*.nii *.nii.gz *.hdr)</source>
        <translation>NIfTI (*.nii *.nii.gz *.hdr)</translation>
    </message>
    <message>
        <source>Raw (*.raw *.img *.dat *.vol)</source>
        <translation>Dados brutos (*.raw *.img *.dat *.vol)</translation>
    </message>
    <message>
        <source>NRRD (*.nrrd)</source>
        <translation>NRRD (*.nrrd)</translation>
    </message>
    <message>
        <source>NIfTI (*.nii.gz *.nii)</source>
        <translation>NIfTI (*.nii.gz *.nii)</translation>
    </message>
    <message>
        <source>MetaImage (*.mha)</source>
        <translation>MetaImage (*.mha)</translation>
    </message>
    <message>
        <source>%1: not a DICOM series source (dicom-series:N[.V]:PATH).</source>
        <translation>%1: não é uma fonte de série DICOM (dicom-series:N[.V]:CAMINHO).</translation>
    </message>
    <message>
        <source>%1: not a volume this program reads (NRRD, MetaImage, NIfTI, VTK, DICOM or raw).</source>
        <translation>%1: não é um volume que este programa lê (NRRD, MetaImage, NIfTI, VTK, DICOM ou raw).</translation>
    </message>
    <message>
        <source>%1: choose .nrrd, .nhdr, .mha, .mhd, .nii, .nii.gz or .vti.</source>
        <translation>%1: escolha .nrrd, .nhdr, .mha, .mhd, .nii, .nii.gz ou .vti.</translation>
    </message>
    <message>
        <source>Volumes (*.nrrd *.nhdr *.mha *.mhd *.nii *.nii.gz *.hdr *.vti *.vtk *.dcm *.raw DICOMDIR)</source>
        <translation>Volumes (*.nrrd *.nhdr *.mha *.mhd *.nii *.nii.gz *.hdr *.vti *.vtk *.dcm *.raw DICOMDIR)</translation>
    </message>
    <message>
        <source>VTK image data (*.vti *.vtk)</source>
        <translation>Dados de imagem VTK (*.vti *.vtk)</translation>
    </message>
    <message>
        <source>VTK image data (*.vti)</source>
        <translation>Dados de imagem VTK (*.vti)</translation>
    </message>
    <message>
        <source>%1: a reduced copy is asked for as reduce:N:SOURCE, N a whole number from 1.</source>
        <translation>%1: uma cópia reduzida é pedida como reduce:N:ORIGEM, N um número inteiro a partir de 1.</translation>
    </message>
    <message>
        <source>%1: a reduced copy is read from raw, NRRD, MetaImage and .vti files; open this one whole.</source>
        <translation>%1: uma cópia reduzida é lida de arquivos raw, NRRD, MetaImage e .vti; abra este inteiro.</translation>
    </message>
    <message>
        <source>%1: a sub-volume is asked for as box:x0,x1,y0,y1,z0,z1:SOURCE, six whole numbers.</source>
        <translation>%1: um subvolume é pedido como box:x0,x1,y0,y1,z0,z1:ORIGEM, seis números inteiros.</translation>
    </message>
    <message>
        <source>%1: a sub-volume is read from raw, NRRD and MetaImage files; open this one whole and use Crop to Box.</source>
        <translation>%1: um subvolume é lido de arquivos raw, NRRD e MetaImage; abra este inteiro e use Recortar à caixa.</translation>
    </message>
</context>
<context>
    <name>tfd::app::AboutPluginsDialog</name>
    <message>
        <source>About Plugins</source>
        <translation>Sobre os plugins</translation>
    </message>
    <message>
        <source>Searched: %1</source>
        <translation>Pesquisado: %1</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nome</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Versão</translation>
    </message>
    <message>
        <source>Category</source>
        <translation>Categoria</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Description / reason</source>
        <translation>Descrição / motivo</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Arquivo</translation>
    </message>
    <message>
        <source>Loaded</source>
        <translation>Carregado</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>Falhou</translation>
    </message>
    <message>
        <source>No plugins were found.</source>
        <translation>Nenhum plugin foi encontrado.</translation>
    </message>
</context>
<context>
    <name>tfd::app::ClippingPlanesPanel</name>
    <message>
        <source>Clipping planes</source>
        <translation>Planos de corte</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>The active plane&apos;s distance from the volume&apos;s centre along its normal (Ctrl+drag in the 3D view sweeps it)</source>
        <translation>A distância do plano ativo ao centro do volume ao longo de sua normal (Ctrl+arrastar na vista 3D o varre)</translation>
    </message>
    <message>
        <source>Active plane at:</source>
        <translation>Plano ativo em:</translation>
    </message>
    <message>
        <source>Remove what any plane removes</source>
        <translation>Remover o que qualquer plano remove</translation>
    </message>
    <message>
        <source>Remove only what all planes remove (a wedge)</source>
        <translation>Remover só o que todos os planos removem (uma cunha)</translation>
    </message>
    <message>
        <source>Several planes: keep what every plane keeps, or cut out only the part every plane removes</source>
        <translation>Vários planos: manter o que todos os planos mantêm, ou recortar só a parte que todos removem</translation>
    </message>
    <message>
        <source>Planes:</source>
        <translation>Planos:</translation>
    </message>
    <message>
        <source>Add Plane</source>
        <translation>Adicionar plano</translation>
    </message>
    <message>
        <source>A plane through the centre facing you, its near half removed (or Shift+double-click in a slice view)</source>
        <translation>Um plano pelo centro voltado para você, sua metade próxima removida (ou Shift+duplo clique numa vista de fatia)</translation>
    </message>
    <message>
        <source>Move clipping plane</source>
        <translation>Mover o plano de corte</translation>
    </message>
    <message>
        <source>Clip only what all planes remove</source>
        <translation>Cortar só o que todos os planos removem</translation>
    </message>
    <message>
        <source>Clip what any plane removes</source>
        <translation>Cortar o que qualquer plano remove</translation>
    </message>
    <message>
        <source>Add a clipping plane</source>
        <translation>Adicionar um plano de corte</translation>
    </message>
    <message>
        <source>Plane %1</source>
        <translation>Plano %1</translation>
    </message>
    <message>
        <source>Make plane %1 the active one</source>
        <translation>Tornar o plano %1 o ativo</translation>
    </message>
    <message>
        <source>on</source>
        <translation>ligado</translation>
    </message>
    <message>
        <source>inset</source>
        <translation>miniatura</translation>
    </message>
    <message>
        <source>Show the plane&apos;s slice over the 3D view</source>
        <translation>Mostrar a fatia do plano sobre a vista 3D</translation>
    </message>
    <message>
        <source>Flip</source>
        <translation>Inverter</translation>
    </message>
    <message>
        <source>Remove the other side</source>
        <translation>Remover o outro lado</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Remover</translation>
    </message>
    <message>
        <source>Make plane %1 active</source>
        <translation>Tornar o plano %1 ativo</translation>
    </message>
    <message>
        <source>Enable clipping plane %1</source>
        <translation>Ativar o plano de corte %1</translation>
    </message>
    <message>
        <source>Disable clipping plane %1</source>
        <translation>Desativar o plano de corte %1</translation>
    </message>
    <message>
        <source>Show plane %1&apos;s slice</source>
        <translation>Mostrar a fatia do plano %1</translation>
    </message>
    <message>
        <source>Hide plane %1&apos;s slice</source>
        <translation>Ocultar a fatia do plano %1</translation>
    </message>
    <message>
        <source>Flip clipping plane %1</source>
        <translation>Inverter o plano de corte %1</translation>
    </message>
    <message>
        <source>Remove clipping plane %1</source>
        <translation>Remover o plano de corte %1</translation>
    </message>
    <message>
        <source>Normal (%1, %2, %3), %4 mm from the centre</source>
        <translation>Normal (%1, %2, %3), a %4 mm do centro</translation>
    </message>
</context>
<context>
    <name>tfd::app::CropBoxPanel</name>
    <message>
        <source>Cropping</source>
        <translation>Recorte</translation>
    </message>
    <message>
        <source>Crop to a box</source>
        <translation>Recortar a uma caixa</translation>
    </message>
    <message>
        <source>Show only part of the volume; drag the box&apos;s handles in the 3D view to move its faces</source>
        <translation>Mostrar só parte do volume; arraste as alças da caixa na vista 3D para mover suas faces</translation>
    </message>
    <message>
        <source>Keep the inside</source>
        <translation>Manter o interior</translation>
    </message>
    <message>
        <source>Remove the inside</source>
        <translation>Remover o interior</translation>
    </message>
    <message>
        <source>Keep what lies in the box, or scoop the box out of the volume</source>
        <translation>Manter o que está na caixa, ou retirar a caixa do volume</translation>
    </message>
    <message>
        <source>voxels</source>
        <translation>voxels</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Voxels: the first and last voxel kept along each grid axis. mm: the faces&apos; distance from the grid&apos;s first face</source>
        <translation>Voxels: o primeiro e o último voxel mantidos ao longo de cada eixo da grade. mm: a distância das faces à primeira face da grade</translation>
    </message>
    <message>
        <source>from</source>
        <translation>de</translation>
    </message>
    <message>
        <source>to</source>
        <translation>até</translation>
    </message>
    <message>
        <source>x (columns):</source>
        <translation>x (colunas):</translation>
    </message>
    <message>
        <source>y (rows):</source>
        <translation>y (linhas):</translation>
    </message>
    <message>
        <source>z (slices):</source>
        <translation>z (fatias):</translation>
    </message>
    <message>
        <source>Whole volume</source>
        <translation>Volume inteiro</translation>
    </message>
    <message>
        <source>Put the box&apos;s faces back on the volume&apos;s</source>
        <translation>Pôr as faces da caixa de volta nas do volume</translation>
    </message>
    <message>
        <source>Crop to Box</source>
        <translation>Recortar à caixa</translation>
    </message>
    <message>
        <source>Replace the volume by the box&apos;s voxels: less memory, and what exports write (undoable)</source>
        <translation>Substituir o volume pelos voxels da caixa: menos memória, e o que as exportações gravam (pode ser desfeito)</translation>
    </message>
    <message>
        <source>Show the crop box</source>
        <translation>Mostrar a caixa de recorte</translation>
    </message>
    <message>
        <source>Hide the crop box</source>
        <translation>Ocultar a caixa de recorte</translation>
    </message>
    <message>
        <source>Keep the crop box&apos;s inside</source>
        <translation>Manter o interior da caixa de recorte</translation>
    </message>
    <message>
        <source>Remove the crop box&apos;s inside</source>
        <translation>Remover o interior da caixa de recorte</translation>
    </message>
    <message>
        <source>Crop box on the whole volume</source>
        <translation>Caixa de recorte no volume inteiro</translation>
    </message>
    <message>
        <source>Cropping the volume to the box</source>
        <translation>Recortando o volume à caixa</translation>
    </message>
    <message>
        <source>Crop to box</source>
        <translation>Recortar à caixa</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Move the crop box</source>
        <translation>Mover a caixa de recorte</translation>
    </message>
    <message>
        <source>Reading the box at full resolution</source>
        <translation>Lendo a caixa em resolução total</translation>
    </message>
    <message>
        <source>Crop to box (full resolution)</source>
        <translation>Recortar à caixa (resolução total)</translation>
    </message>
</context>
<context>
    <name>tfd::app::DicomBrowserDialog</name>
    <message>
        <source>DICOM Series in %1</source>
        <translation>Séries DICOM em %1</translation>
    </message>
    <message>
        <source>Patient / study / series</source>
        <translation>Paciente / estudo / série</translation>
    </message>
    <message>
        <source>Modality</source>
        <translation>Modalidade</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Data</translation>
    </message>
    <message>
        <source>Images</source>
        <translation>Imagens</translation>
    </message>
    <message>
        <source>Dimensions</source>
        <translation>Dimensões</translation>
    </message>
    <message>
        <source>Spacing (mm)</source>
        <translation>Espaçamento (mm)</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Avisos</translation>
    </message>
    <message>
        <source>(no name)</source>
        <translation>(sem nome)</translation>
    </message>
    <message>
        <source>(study)</source>
        <translation>(estudo)</translation>
    </message>
    <message>
        <source>(no description)</source>
        <translation>(sem descrição)</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) skipped</source>
        <translation>
            <numerusform>%n arquivo ignorado</numerusform>
            <numerusform>%n arquivos ignorados</numerusform>
        </translation>
    </message>
    <message>
        <source>File</source>
        <translation>Arquivo</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Motivo</translation>
    </message>
    <message numerus="yes">
        <source>%1 x %n volume(s)</source>
        <translation>
            <numerusform>%1 x %n volume</numerusform>
            <numerusform>%1 x %n volumes</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tfd::app::ExportImageDialog</name>
    <message>
        <source>Colour legend (scalar bar in data units)</source>
        <translation>Legenda de cores (barra escalar em unidades dos dados)</translation>
    </message>
    <message>
        <source>Export Image</source>
        <translation>Exportar Imagem</translation>
    </message>
    <message>
        <source>Only a 1D transfer function has one colour per value</source>
        <translation>Só uma função de transferência 1D tem uma cor por valor</translation>
    </message>
    <message>
        <source>Size (width x height):</source>
        <translation>Tamanho (largura x altura):</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a size from 1x1 to 16384x16384.</source>
        <translation>&quot;%1&quot; não é um tamanho de 1x1 a 16384x16384.</translation>
    </message>
</context>
<context>
    <name>tfd::app::Exporter</name>
    <message>
        <source>Import Transfer Function</source>
        <translation>Importar função de transferência</translation>
    </message>
    <message>
        <source>%1 holds %2 colour maps. Import:</source>
        <translation>%1 contém %2 mapas de cores. Importar:</translation>
    </message>
    <message>
        <source>Import %1</source>
        <translation>Importar %1</translation>
    </message>
    <message>
        <source>Import %1 from %2</source>
        <translation>Importar %1 de %2</translation>
    </message>
    <message>
        <source>Imported %1 with its shading: %2, ambient %3, diffuse %4, specular %5, power %6 (View &gt; Rendering).</source>
        <translation>%1 importado com seu sombreamento: %2, ambiente %3, difusa %4, especular %5, expoente %6 (Exibir &gt; Renderização).</translation>
    </message>
    <message>
        <source>on</source>
        <translation>ligado</translation>
    </message>
    <message>
        <source>off</source>
        <translation>desligado</translation>
    </message>
    <message>
        <source>Imported %1</source>
        <translation>Importado: %1</translation>
    </message>
    <message>
        <source>Export Transfer Function</source>
        <translation>Exportar função de transferência</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Exportado: %1</translation>
    </message>
    <message>
        <source>Exported %1; the format cannot hold: %2.</source>
        <translation>%1 exportado; o formato não comporta: %2.</translation>
    </message>
    <message>
        <source>Export Image</source>
        <translation>Exportar imagem</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Imagens PNG (*.png)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Exported %1 (%2 x %3)</source>
        <translation>Exportado %1 (%2 x %3)</translation>
    </message>
    <message>
        <source>Export Movie</source>
        <translation>Exportar Filme</translation>
    </message>
    <message>
        <source>MP4 video, H.264 (*.mp4);;WebM video, VP9 (*.webm);;PNG frames (a folder name)</source>
        <translation>Vídeo MP4, H.264 (*.mp4);;Vídeo WebM, VP9 (*.webm);;Quadros PNG (um nome de pasta)</translation>
    </message>
    <message>
        <source>Movie %1</source>
        <translation>Filme %1</translation>
    </message>
    <message>
        <source>Exported %1: %2 frames in %3 s</source>
        <translation>%1 exportado: %2 quadros em %3 s</translation>
    </message>
    <message>
        <source>The movie %1 was cancelled.</source>
        <translation>O filme %1 foi cancelado.</translation>
    </message>
    <message>
        <source>Export to ParaView</source>
        <translation>Exportar para o ParaView</translation>
    </message>
    <message>
        <source>Exported to ParaView in %1: run &quot;pvpython %2&quot; (or pvbatch, or mpiexec -n N pvbatch, with --screenshot out.png).</source>
        <translation>Exportado para o ParaView em %1: execute &quot;pvpython %2&quot; (ou pvbatch, ou mpiexec -n N pvbatch, com --screenshot saida.png).</translation>
    </message>
    <message>
        <source>ParaView does not get: %1.</source>
        <translation>O ParaView não recebe: %1.</translation>
    </message>
</context>
<context>
    <name>tfd::app::FieldSelector</name>
    <message>
        <source>Field</source>
        <translation>Campo</translation>
    </message>
    <message>
        <source>The field the transfer function, its histogram, boundary emphasis, the slice views and the probe use</source>
        <translation>O campo que a função de transferência, seu histograma, a ênfase de fronteiras, as fatias e a sonda usam</translation>
    </message>
    <message>
        <source> Field </source>
        <translation> Campo </translation>
    </message>
    <message>
        <source>field %1</source>
        <translation>campo %1</translation>
    </message>
</context>
<context>
    <name>tfd::app::JobProgressWidget</name>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Cancel the running background work</source>
        <translation>Cancelar o trabalho em segundo plano</translation>
    </message>
    <message numerus="yes">
        <source>%1 (+%n more)</source>
        <translation>
            <numerusform>%1 (+%n outro)</numerusform>
            <numerusform>%1 (+%n outros)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tfd::app::LightKitPanel</name>
    <message>
        <source>Lights</source>
        <translation>Luzes</translation>
    </message>
    <message>
        <source>Default (head light)</source>
        <translation>Padrão (luz de cabeça)</translation>
    </message>
    <message>
        <source>Studio (key, fill, back, head)</source>
        <translation>Estúdio (principal, preenchimento, traseira, cabeça)</translation>
    </message>
    <message>
        <source>Flat (even, matte)</source>
        <translation>Plana (uniforme, fosca)</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>Personalizada</translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation>Predefinição:</translation>
    </message>
    <message>
        <source>Lights follow the camera</source>
        <translation>As luzes seguem a câmera</translation>
    </message>
    <message>
        <source>On: key, fill and back lights turn with the view. Off: they stay fixed to the volume, which shows its other sides in shadow as it turns (the head light is always at the eye)</source>
        <translation>Ligado: as luzes principal, de preenchimento e traseira giram com a vista. Desligado: ficam fixas no volume, que mostra seus outros lados na sombra ao girar (a luz de cabeça está sempre no olho)</translation>
    </message>
    <message>
        <source>azimuth</source>
        <translation>azimute</translation>
    </message>
    <message>
        <source>elevation</source>
        <translation>elevação</translation>
    </message>
    <message>
        <source>intensity</source>
        <translation>intensidade</translation>
    </message>
    <message>
        <source>warmth</source>
        <translation>calor</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>Principal</translation>
    </message>
    <message>
        <source>Fill</source>
        <translation>Preenchimento</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Traseira</translation>
    </message>
    <message>
        <source>Head</source>
        <translation>Cabeça</translation>
    </message>
    <message>
        <source>0: cool (blue-white), 0.5: white, 1: warm (yellow-white)</source>
        <translation>0: fria (branco-azulada), 0,5: branca, 1: quente (branco-amarelada)</translation>
    </message>
    <message>
        <source>Change the lights</source>
        <translation>Alterar as luzes</translation>
    </message>
    <message>
        <source>Light preset: %1</source>
        <translation>Predefinição de luzes: %1</translation>
    </message>
</context>
<context>
    <name>tfd::app::MainWindow</name>
    <message>
        <source>3D view</source>
        <translation>Vista 3D</translation>
    </message>
    <message>
        <source>Rendering with %1</source>
        <translation>Renderizando com %1</translation>
    </message>
    <message numerus="yes">
        <source>%n plugin(s) could not be loaded: see Plugins &gt; About Plugins.</source>
        <translation>
            <numerusform>%n plugin não pôde ser carregado: veja Plugins &gt; Sobre os plugins.</numerusform>
            <numerusform>%n plugins não puderam ser carregados: veja Plugins &gt; Sobre os plugins.</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Arquivo</translation>
    </message>
    <message>
        <source>&amp;Open Volume...</source>
        <translation>&amp;Abrir volume...</translation>
    </message>
    <message>
        <source>Open &amp;Sample Volume</source>
        <translation>Abrir volume de &amp;amostra</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;recente</translation>
    </message>
    <message>
        <source>Open Sess&amp;ion...</source>
        <translation>Abrir sess&amp;ão...</translation>
    </message>
    <message>
        <source>Open Session</source>
        <translation>Abrir sessão</translation>
    </message>
    <message>
        <source>TF Designer sessions (*.tfds)</source>
        <translation>Sessões do TF Designer (*.tfds)</translation>
    </message>
    <message>
        <source>Save Session &amp;As...</source>
        <translation>Salvar sessão &amp;como...</translation>
    </message>
    <message>
        <source>Save Session</source>
        <translation>Salvar sessão</translation>
    </message>
    <message>
        <source>&amp;Export Image...</source>
        <translation>&amp;Exportar imagem...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>Sai&amp;r</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Desfazer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Refazer</translation>
    </message>
    <message>
        <source>&amp;Preferences...</source>
        <translation>&amp;Preferências...</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>E&amp;xibir</translation>
    </message>
    <message>
        <source>Undo History</source>
        <translation>Histórico de desfazer</translation>
    </message>
    <message>
        <source>&amp;Plugins</source>
        <translation>&amp;Plugins</translation>
    </message>
    <message>
        <source>&amp;About Plugins...</source>
        <translation>&amp;Sobre os plugins...</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Aj&amp;uda</translation>
    </message>
    <message>
        <source>&amp;About TF Designer</source>
        <translation>&amp;Sobre o TF Designer</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Sobre o &amp;Qt</translation>
    </message>
    <message>
        <source>%1 x %2 x %3 %4</source>
        <translation>%1 x %2 x %3 %4</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Aberto: %1</translation>
    </message>
    <message>
        <source>No volume</source>
        <translation>Nenhum volume</translation>
    </message>
    <message>
        <source>Sample phantom</source>
        <translation>Fantoma de amostra</translation>
    </message>
    <message>
        <source>%1%2 - TF Designer</source>
        <translation>%1%2 - TF Designer</translation>
    </message>
    <message>
        <source>About TF Designer</source>
        <translation>Sobre o TF Designer</translation>
    </message>
    <message>
        <source>&lt;h3&gt;TF Designer %1&lt;/h3&gt;&lt;p&gt;Design transfer functions for direct volume rendering: a gallery generated by boundary emphasis and evolved by picking parents, a manual editor, a history tree, and self-organizing maps for multi-attribute data.&lt;/p&gt;&lt;p&gt;Renderer: %2&lt;/p&gt;</source>
        <translation>&lt;h3&gt;TF Designer %1&lt;/h3&gt;&lt;p&gt;Projete funções de transferência para visualização volumétrica direta: uma galeria gerada por ênfase de fronteiras e evoluída pela escolha de pais, um editor manual, uma árvore de histórico e mapas auto-organizáveis para dados multiatributo.&lt;/p&gt;&lt;p&gt;Renderizador: %2&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&amp;Import Transfer Function...</source>
        <translation>&amp;Importar função de transferência...</translation>
    </message>
    <message>
        <source>Import Transfer Function</source>
        <translation>Importar função de transferência</translation>
    </message>
    <message>
        <source>E&amp;xport Transfer Function...</source>
        <translation>E&amp;xportar função de transferência...</translation>
    </message>
    <message>
        <source>Export Transfer Function</source>
        <translation>Exportar função de transferência</translation>
    </message>
    <message>
        <source>Open Volume (several files: one multi-field volume)</source>
        <translation>Abrir volume (vários arquivos: um volume de vários campos)</translation>
    </message>
    <message>
        <source>Open &amp;DICOM Folder...</source>
        <translation>Abrir pasta &amp;DICOM...</translation>
    </message>
    <message>
        <source>Open DICOM Folder (a PACS export, CD or USB)</source>
        <translation>Abrir pasta DICOM (exportação de PACS, CD ou USB)</translation>
    </message>
    <message>
        <source>Slices (MPR)</source>
        <translation>Fatias (MPR)</translation>
    </message>
    <message>
        <source>Rendering</source>
        <translation>Renderização</translation>
    </message>
    <message>
        <source>Reset &amp;Layout</source>
        <translation>Restaurar &amp;Layout</translation>
    </message>
    <message>
        <source>Dismiss</source>
        <translation>Dispensar</translation>
    </message>
    <message>
        <source>Export &amp;Movie...</source>
        <translation>Exportar &amp;Filme...</translation>
    </message>
    <message>
        <source>Export to &amp;ParaView...</source>
        <translation>Exportar para o &amp;ParaView...</translation>
    </message>
    <message>
        <source>Export to ParaView: choose a folder</source>
        <translation>Exportar para o ParaView: escolha uma pasta</translation>
    </message>
    <message>
        <source>&amp;Memory...</source>
        <translation>&amp;Memória...</translation>
    </message>
    <message>
        <source>3D view: %1</source>
        <translation>vista 3D: %1</translation>
    </message>
    <message>
        <source>thumbnails: %1</source>
        <translation>miniaturas: %1</translation>
    </message>
    <message>
        <source>Memory</source>
        <translation>Memória</translation>
    </message>
    <message>
        <source>Where the memory for the open volume goes (MiB):</source>
        <translation>Para onde vai a memória do volume aberto (MiB):</translation>
    </message>
    <message>
        <source>No volume is open.</source>
        <translation>Nenhum volume está aberto.</translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation>&amp;Guia do Usuário</translation>
    </message>
    <message>
        <source>Crop to Box</source>
        <translation>Recortar à caixa</translation>
    </message>
</context>
<context>
    <name>tfd::app::MovieDialog</name>
    <message>
        <source>Colour legend (scalar bar in data units)</source>
        <translation>Legenda de cores (barra escalar em unidades dos dados)</translation>
    </message>
    <message>
        <source>Export Movie</source>
        <translation>Exportar Filme</translation>
    </message>
    <message>
        <source>Turntable (around the vertical axis)</source>
        <translation>Giro (em torno do eixo vertical)</translation>
    </message>
    <message>
        <source>Turntable (over the top)</source>
        <translation>Giro (por cima)</translation>
    </message>
    <message>
        <source>Sweep of the clipping plane</source>
        <translation>Varredura do plano de corte</translation>
    </message>
    <message numerus="yes">
        <source>Walk through the history&apos;s %n node(s)</source>
        <translation>
            <numerusform>Passeio pelo nó do histórico (%n)</numerusform>
            <numerusform>Passeio pelos %n nós do histórico</numerusform>
        </translation>
    </message>
    <message>
        <source> degrees</source>
        <translation> graus</translation>
    </message>
    <message>
        <source> frames/s</source>
        <translation> quadros/s</translation>
    </message>
    <message>
        <source>Motion:</source>
        <translation>Movimento:</translation>
    </message>
    <message>
        <source>Turn:</source>
        <translation>Giro:</translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation>Quadros:</translation>
    </message>
    <message>
        <source>Rate:</source>
        <translation>Taxa:</translation>
    </message>
    <message>
        <source>Size (width, height):</source>
        <translation>Tamanho (largura, altura):</translation>
    </message>
    <message>
        <source>Sweep of the crop box&apos;s top face</source>
        <translation>Varredura da face superior da caixa de recorte</translation>
    </message>
</context>
<context>
    <name>tfd::app::MprPanel</name>
    <message>
        <source>Window / level: right-drag in a view, or</source>
        <translation>Janela / nível: arraste com o botão direito numa vista, ou</translation>
    </message>
    <message>
        <source>%1 (C %2, W %3)</source>
        <translation>%1 (C %2, L %3)</translation>
    </message>
    <message>
        <source>Full range</source>
        <translation>Faixa completa</translation>
    </message>
    <message>
        <source>Centre %1, width %2</source>
        <translation>Centro %1, largura %2</translation>
    </message>
    <message>
        <source>Slice</source>
        <translation>Corte</translation>
    </message>
    <message>
        <source>Slab MIP</source>
        <translation>MIP em placa</translation>
    </message>
    <message>
        <source>Slab MinIP</source>
        <translation>MinIP em placa</translation>
    </message>
    <message>
        <source>Slab mean</source>
        <translation>Média em placa</translation>
    </message>
    <message>
        <source>Show the highest, lowest or mean value of the slices within the slab around each slice</source>
        <translation>Mostra o maior, o menor ou o valor médio dos cortes dentro da placa em torno de cada corte</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Slab thickness along each view&apos;s slice direction</source>
        <translation>Espessura da placa na direção dos cortes de cada vista</translation>
    </message>
    <message>
        <source>Click: move the crosshair. Wheel: next slice.
Double-click: clipping plane here (Shift: another one).</source>
        <translation>Clique: mover a mira. Roda: próxima fatia.
Duplo clique: plano de corte aqui (Shift: outro).</translation>
    </message>
</context>
<context>
    <name>tfd::app::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Preferências</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Padrão do sistema</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Idioma:</translation>
    </message>
    <message>
        <source>A new language takes effect the next time TF Designer starts.</source>
        <translation>Um novo idioma entra em vigor na próxima vez que o TF Designer for iniciado.</translation>
    </message>
</context>
<context>
    <name>tfd::app::RawImportDialog</name>
    <message>
        <source>Open Raw Volume: %1</source>
        <translation>Abrir volume bruto: %1</translation>
    </message>
    <message>
        <source>%1 holds %2 bytes and no header describing them.</source>
        <translation>%1 contém %2 bytes e nenhum cabeçalho que os descreva.</translation>
    </message>
    <message>
        <source>Dimensions (x, y, z):</source>
        <translation>Dimensões (x, y, z):</translation>
    </message>
    <message>
        <source>Voxel type:</source>
        <translation>Tipo de voxel:</translation>
    </message>
    <message>
        <source>Little endian (PC)</source>
        <translation>Little endian (PC)</translation>
    </message>
    <message>
        <source>Big endian</source>
        <translation>Big endian</translation>
    </message>
    <message>
        <source>Byte order:</source>
        <translation>Ordem dos bytes:</translation>
    </message>
    <message>
        <source>The voxels end the file (skip whatever comes first)</source>
        <translation>Os voxels terminam o arquivo (pular o que vier antes)</translation>
    </message>
    <message>
        <source>Header bytes:</source>
        <translation>Bytes de cabeçalho:</translation>
    </message>
    <message>
        <source>Spacing (x, y, z):</source>
        <translation>Espaçamento (x, y, z):</translation>
    </message>
    <message>
        <source>The file holds exactly these %1 bytes.</source>
        <translation>O arquivo contém exatamente estes %1 bytes.</translation>
    </message>
    <message>
        <source>These voxels take %1 of the file&apos;s %2 bytes; the rest is left unread.</source>
        <translation>Estes voxels ocupam %1 dos %2 bytes do arquivo; o resto não é lido.</translation>
    </message>
    <message>
        <source>These voxels need %1 bytes, but the file holds only %2.</source>
        <translation>Estes voxels precisam de %1 bytes, mas o arquivo contém só %2.</translation>
    </message>
</context>
<context>
    <name>tfd::app::RenderSettingsPanel</name>
    <message>
        <source>Rendering</source>
        <translation>Renderização</translation>
    </message>
    <message>
        <source>Ray casting (faster)</source>
        <translation>Lançamento de raios (mais rápido)</translation>
    </message>
    <message>
        <source>View-aligned slices</source>
        <translation>Fatias alinhadas à vista</translation>
    </message>
    <message>
        <source>Ray casting stops at opaque material and skips empty blocks; the slicer is the source system&apos;s 3D-texture method</source>
        <translation>O lançamento de raios para em material opaco e salta blocos vazios; as fatias são o método de textura 3D do sistema original</translation>
    </message>
    <message>
        <source>Back-end:</source>
        <translation>Método:</translation>
    </message>
    <message>
        <source> voxel</source>
        <translation> voxel</translation>
    </message>
    <message>
        <source>Distance between samples (or slices); while you rotate, the view takes four times this</source>
        <translation>Distância entre amostras (ou fatias); enquanto você gira, a vista usa quatro vezes esta</translation>
    </message>
    <message>
        <source>Sample distance:</source>
        <translation>Distância entre amostras:</translation>
    </message>
    <message>
        <source>Full pre-integration</source>
        <translation>Pré-integração completa</translation>
    </message>
    <message>
        <source>Simplified pre-integration</source>
        <translation>Pré-integração simplificada</translation>
    </message>
    <message>
        <source>Post-classification</source>
        <translation>Pós-classificação</translation>
    </message>
    <message>
        <source>Pre-integration integrates the TF between samples, so thin features show at few samples; full pre-integration also attenuates inside each slab</source>
        <translation>A pré-integração integra a FT entre amostras, de modo que detalhes finos aparecem com poucas amostras; a completa também atenua dentro de cada segmento</translation>
    </message>
    <message>
        <source>Classification:</source>
        <translation>Classificação:</translation>
    </message>
    <message>
        <source>Skip empty space</source>
        <translation>Saltar espaço vazio</translation>
    </message>
    <message>
        <source>Jitter ray starts</source>
        <translation>Perturbar o início dos raios</translation>
    </message>
    <message>
        <source>Turns wood-grain rings at large sample distances into fine noise</source>
        <translation>Transforma os anéis de grandes distâncias entre amostras em ruído fino</translation>
    </message>
    <message>
        <source>Shading</source>
        <translation>Sombreamento</translation>
    </message>
    <message>
        <source>Blinn-Phong shading</source>
        <translation>Sombreamento de Blinn-Phong</translation>
    </message>
    <message>
        <source>Ambient:</source>
        <translation>Ambiente:</translation>
    </message>
    <message>
        <source>Diffuse:</source>
        <translation>Difusa:</translation>
    </message>
    <message>
        <source>Specular:</source>
        <translation>Especular:</translation>
    </message>
    <message>
        <source>Shininess:</source>
        <translation>Brilho:</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Câmera</translation>
    </message>
    <message>
        <source>Perspective projection</source>
        <translation>Projeção em perspectiva</translation>
    </message>
    <message>
        <source>Anterior</source>
        <translation>Anterior</translation>
    </message>
    <message>
        <source>Posterior</source>
        <translation>Posterior</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Esquerda</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Direita</translation>
    </message>
    <message>
        <source>Superior</source>
        <translation>Superior</translation>
    </message>
    <message>
        <source>Inferior</source>
        <translation>Inferior</translation>
    </message>
    <message>
        <source>Look at the patient from the %1 side (patient LPS where the volume knows it)</source>
        <translation>Olhar o paciente pelo lado: %1 (LPS do paciente quando o volume o informa)</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Redefinir</translation>
    </message>
    <message>
        <source>up to %1 slices</source>
        <translation>até %1 fatias</translation>
    </message>
    <message>
        <source>up to %1 samples a ray</source>
        <translation>até %1 amostras por raio</translation>
    </message>
    <message>
        <source>Composite (volume rendering)</source>
        <translation>Composição (renderização volumétrica)</translation>
    </message>
    <message>
        <source>Maximum intensity (MIP)</source>
        <translation>Intensidade máxima (MIP)</translation>
    </message>
    <message>
        <source>Minimum intensity (MinIP)</source>
        <translation>Intensidade mínima (MinIP)</translation>
    </message>
    <message>
        <source>Average intensity</source>
        <translation>Intensidade média</translation>
    </message>
    <message>
        <source>MIP, MinIP and average project one value per ray (the highest, the lowest or the mean) and show the TF&apos;s colour and opacity for it: CT angiography, lung, bone. They apply to 1D TFs and are drawn by ray casting, unshaded; other TF kinds are composited</source>
        <translation>MIP, MinIP e média projetam um valor por raio (o maior, o menor ou a média) e mostram a cor e a opacidade da FT para ele: angiotomografia, pulmão, osso. Aplicam-se a FTs 1D e são desenhadas por lançamento de raios, sem sombreamento; outros tipos de FT são compostos</translation>
    </message>
    <message>
        <source>Projection:</source>
        <translation>Projeção:</translation>
    </message>
    <message>
        <source>Change the rendering</source>
        <translation>Alterar a renderização</translation>
    </message>
    <message>
        <source>Change %1</source>
        <translation>Alterar %1</translation>
    </message>
</context>
<context>
    <name>tfd::app::SessionController</name>
    <message>
        <source>Open Session</source>
        <translation>Abrir sessão</translation>
    </message>
    <message>
        <source>%1 is not the volume this session was made with (its checksum differs). Apply the session&apos;s transfer functions to it anyway?</source>
        <translation>%1 não é o volume com que esta sessão foi feita (a soma de verificação difere). Aplicar as funções de transferência da sessão mesmo assim?</translation>
    </message>
    <message>
        <source>The state of the plugin &quot;%1&quot; is kept unchanged: the plugin is not loaded.</source>
        <translation>O estado do plugin &quot;%1&quot; é mantido inalterado: o plugin não está carregado.</translation>
    </message>
    <message>
        <source>Recovered the autosaved work.</source>
        <translation>O trabalho salvo automaticamente foi recuperado.</translation>
    </message>
    <message>
        <source>Session %1 opened</source>
        <translation>Sessão %1 aberta</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Falha no salvamento automático: %1</translation>
    </message>
    <message>
        <source>Recover Work</source>
        <translation>Recuperar trabalho</translation>
    </message>
    <message>
        <source>TF Designer did not close normally. Recover the work autosaved at %1?</source>
        <translation>O TF Designer não foi fechado normalmente. Recuperar o trabalho salvo automaticamente em %1?</translation>
    </message>
    <message>
        <source>Save Session</source>
        <translation>Salvar sessão</translation>
    </message>
    <message>
        <source>Session saved to %1</source>
        <translation>Sessão salva em %1</translation>
    </message>
    <message>
        <source>%1: the session names no volume.</source>
        <translation>%1: a sessão não indica nenhum volume.</translation>
    </message>
    <message>
        <source>Where is %1 now?</source>
        <translation>Onde está %1 agora?</translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation>Alterações não salvas</translation>
    </message>
    <message>
        <source>The transfer function has changed since the session was last saved. Save the session first?</source>
        <translation>A função de transferência mudou desde que a sessão foi salva. Salvar a sessão primeiro?</translation>
    </message>
    <message>
        <source>TF Designer sessions (*.tfds)</source>
        <translation>Sessões do TF Designer (*.tfds)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>tfd::app::ShadowsPanel</name>
    <message>
        <source>Occlusion and shadows</source>
        <translation>Oclusão e sombras</translation>
    </message>
    <message>
        <source>Ambient occlusion</source>
        <translation>Oclusão ambiente</translation>
    </message>
    <message>
        <source>Darkens pockets, folds and crevices by how much of their neighbourhood the visible tissue fills</source>
        <translation>Escurece cavidades, dobras e fendas conforme o quanto o tecido visível preenche a sua vizinhança</translation>
    </message>
    <message>
        <source>Shadows from the key light</source>
        <translation>Sombras da luz principal</translation>
    </message>
    <message>
        <source>Soft shadows the visible tissue casts in the key light (Lights: Key)</source>
        <translation>Sombras suaves que o tecido visível projeta sob a luz principal (Luzes: Principal)</translation>
    </message>
    <message>
        <source>The key light is off: shadows come from it (turn it on in Lights, or choose the Studio preset).</source>
        <translation>A luz principal está desligada: as sombras vêm dela (ligue-a em Luzes, ou escolha a predefinição Estúdio).</translation>
    </message>
    <message>
        <source>Shadows</source>
        <translation>Sombras</translation>
    </message>
</context>
<context>
    <name>tfd::app::SliceView</name>
    <message>
        <source>%1  %2 / %3</source>
        <translation>%1  %2 / %3</translation>
    </message>
    <message>
        <source>Clip at the %1 slice</source>
        <translation>Cortar na fatia %1</translation>
    </message>
    <message>
        <source>  · %1 of %2-%3</source>
        <translation>  · %1 de %2-%3</translation>
    </message>
    <message>
        <source>MIP</source>
        <translation>MIP</translation>
    </message>
    <message>
        <source>MinIP</source>
        <translation>MinIP</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>média</translation>
    </message>
    <message>
        <source>Add a clipping plane at the %1 slice</source>
        <translation>Adicionar um plano de corte na fatia %1</translation>
    </message>
</context>
<context>
    <name>tfd::app::UserGuideDialog</name>
    <message>
        <source>TF Designer User Guide</source>
        <translation>Guia do Usuário do TF Designer</translation>
    </message>
    <message>
        <source>The user guide (USER_GUIDE.md) is not installed here: it is in the package&apos;s share/doc/tfdesigner folder, and in docs/ of the sources.</source>
        <translation>O guia do usuário (USER_GUIDE.md) não está instalado aqui: ele fica na pasta share/doc/tfdesigner do pacote e em docs/ das fontes.</translation>
    </message>
</context>
<context>
    <name>tfd::app::ViewActions</name>
    <message>
        <source>&amp;Reset Camera</source>
        <translation>&amp;Redefinir câmera</translation>
    </message>
    <message>
        <source>&amp;Shading</source>
        <translation>&amp;Sombreamento</translation>
    </message>
    <message>
        <source>&amp;Pre-integration</source>
        <translation>&amp;Pré-integração</translation>
    </message>
    <message>
        <source>Integrate the TF between samples: thin TF features show without rings</source>
        <translation>Integrar a FT entre amostras: detalhes finos da FT aparecem sem anéis</translation>
    </message>
    <message>
        <source>High-Quality &amp;Map TFs</source>
        <translation>&amp;FTs de Mapa em Alta Qualidade</translation>
    </message>
    <message>
        <source>Map TFs (looked up through per-voxel map coordinates): evaluate the TF at every voxel and shade with the opacity gradient (slower to update; the live preview keeps the fast path)</source>
        <translation>TFs de mapa (consultadas pelas coordenadas no mapa de cada voxel): avalia a TF em cada voxel e sombreia com o gradiente de opacidade (mais lento para atualizar; a pré-visualização ao vivo mantém o caminho rápido)</translation>
    </message>
    <message>
        <source>&amp;Clipping Plane</source>
        <translation>Plano de &amp;corte</translation>
    </message>
    <message>
        <source>Ctrl+drag in the view sweeps the plane</source>
        <translation>Ctrl+arrastar na vista desloca o plano</translation>
    </message>
    <message>
        <source>Enable clipping plane</source>
        <translation>Ativar plano de corte</translation>
    </message>
    <message>
        <source>Disable clipping plane</source>
        <translation>Desativar plano de corte</translation>
    </message>
    <message>
        <source>Standard &amp;Views</source>
        <translation>&amp;Vistas padrão</translation>
    </message>
    <message>
        <source>&amp;Anterior</source>
        <translation>&amp;Anterior</translation>
    </message>
    <message>
        <source>&amp;Posterior</source>
        <translation>&amp;Posterior</translation>
    </message>
    <message>
        <source>&amp;Left</source>
        <translation>&amp;Esquerda</translation>
    </message>
    <message>
        <source>&amp;Right</source>
        <translation>&amp;Direita</translation>
    </message>
    <message>
        <source>&amp;Superior</source>
        <translation>&amp;Superior</translation>
    </message>
    <message>
        <source>&amp;Inferior</source>
        <translation>&amp;Inferior</translation>
    </message>
    <message>
        <source>P&amp;erspective Projection</source>
        <translation>Projeção em p&amp;erspectiva</translation>
    </message>
    <message>
        <source>Crop &amp;Box</source>
        <translation>Caixa de &amp;recorte</translation>
    </message>
    <message>
        <source>Show part of the volume: drag the box&apos;s handles in the view, or set its faces in the Rendering dock</source>
        <translation>Mostrar parte do volume: arraste as alças da caixa na vista, ou defina suas faces no painel Renderização</translation>
    </message>
    <message>
        <source>Show the crop box</source>
        <translation>Mostrar a caixa de recorte</translation>
    </message>
    <message>
        <source>Hide the crop box</source>
        <translation>Ocultar a caixa de recorte</translation>
    </message>
    <message>
        <source>Shading on</source>
        <translation>Sombreamento ligado</translation>
    </message>
    <message>
        <source>Shading off</source>
        <translation>Sombreamento desligado</translation>
    </message>
    <message>
        <source>Pre-integration on</source>
        <translation>Pré-integração ligada</translation>
    </message>
    <message>
        <source>Pre-integration off</source>
        <translation>Pré-integração desligada</translation>
    </message>
</context>
<context>
    <name>tfd::app::VolumeOpener</name>
    <message>
        <source>Opened with Notes</source>
        <translation>Aberto com observações</translation>
    </message>
    <message>
        <source>%1 was opened; please note:</source>
        <translation>%1 foi aberto; observe:</translation>
    </message>
    <message>
        <source>Opening %1...</source>
        <translation>Abrindo %1...</translation>
    </message>
    <message>
        <source>Opening %1</source>
        <translation>Abrindo %1</translation>
    </message>
    <message>
        <source>Opening %1 was cancelled.</source>
        <translation>A abertura de %1 foi cancelada.</translation>
    </message>
    <message>
        <source>Open Volume</source>
        <translation>Abrir volume</translation>
    </message>
    <message>
        <source>Looking for DICOM series in %1...</source>
        <translation>Procurando séries DICOM em %1...</translation>
    </message>
    <message>
        <source>Scanning %1</source>
        <translation>Varrendo %1</translation>
    </message>
    <message>
        <source>Scanning %1 was cancelled.</source>
        <translation>A varredura de %1 foi cancelada.</translation>
    </message>
    <message>
        <source>Open DICOM</source>
        <translation>Abrir DICOM</translation>
    </message>
    <message>
        <source>%1 holds no DICOM series that can be opened (%2 files skipped).
%3</source>
        <translation>%1 não contém série DICOM que possa ser aberta (%2 arquivos ignorados).
%3</translation>
    </message>
    <message>
        <source>series %1</source>
        <translation>série %1</translation>
    </message>
    <message>
        <source>Opening was cancelled.</source>
        <translation>A abertura foi cancelada.</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) in the folder were skipped (File &gt; Open DICOM Folder lists them).</source>
        <translation>
            <numerusform>%n arquivo da pasta foi ignorado (Arquivo &gt; Abrir pasta DICOM o lista).</numerusform>
            <numerusform>%n arquivos da pasta foram ignorados (Arquivo &gt; Abrir pasta DICOM os lista).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tfd::app::VolumeView</name>
    <message>
        <source>OpenGL 3.3 is not available; the view cannot draw</source>
        <translation>OpenGL 3.3 não está disponível; a vista não pode desenhar</translation>
    </message>
    <message>
        <source>Sweep clipping plane</source>
        <translation>Deslocar plano de corte</translation>
    </message>
    <message>
        <source>value %1</source>
        <translation>valor %1</translation>
    </message>
    <message>
        <source>Turn clipping plane</source>
        <translation>Girar plano de corte</translation>
    </message>
    <message>
        <source>no transfer function</source>
        <translation>nenhuma função de transferência</translation>
    </message>
    <message>
        <source>Colouring every voxel of the map TF</source>
        <translation>Colorindo cada voxel da FT de mapa</translation>
    </message>
    <message>
        <source>Move a face of the crop box</source>
        <translation>Mover uma face da caixa de recorte</translation>
    </message>
    <message>
        <source>Clipping plane %1&apos;s slice: hover to probe a voxel, click to raise its opacity</source>
        <translation>Fatia do plano de corte %1: passe o cursor para sondar um voxel, clique para aumentar sua opacidade</translation>
    </message>
    <message>
        <source>Left drag: rotate · Middle or Shift+left drag: pan · Right drag or wheel: zoom · Ctrl+left drag: sweep the clipping plane · Ctrl+Shift+left drag: turn it · drag a crop box handle: move that face · Alt+click: what is this? (the value ranges that make the pixel)</source>
        <translation>Arrastar com o botão esquerdo: girar · botão do meio ou Shift+esquerdo: deslocar · botão direito ou roda: zoom · Ctrl+esquerdo: varrer o plano de corte · Ctrl+Shift+esquerdo: girá-lo · arrastar uma alça da caixa de recorte: mover essa face · Alt+clique: o que é isto? (as faixas de valores que formam o pixel)</translation>
    </message>
    <message>
        <source>Visibility histogram</source>
        <translation>Histograma de visibilidade</translation>
    </message>
    <message>
        <source>This graphics driver could not compile the renderer&apos;s shader: %1</source>
        <translation>Este driver gráfico não conseguiu compilar o shader do renderizador: %1</translation>
    </message>
</context>
<context>
    <name>tfd::boundary::BoundaryPanel</name>
    <message>
        <source>Generate TF</source>
        <translation>Gerar FT</translation>
    </message>
    <message>
        <source>Make 2D TF</source>
        <translation>Criar TF 2D</translation>
    </message>
    <message>
        <source> vx</source>
        <translation> vx</translation>
    </message>
    <message>
        <source> % of g max</source>
        <translation> % do g máx</translation>
    </message>
    <message>
        <source> sigma</source>
        <translation> sigma</translation>
    </message>
    <message>
        <source> % of its interval</source>
        <translation> % de seu intervalo</translation>
    </message>
    <message>
        <source>The widest a boundary&apos;s triangle may be; each is drawn between 40 % of this and this</source>
        <translation>A maior largura que o triângulo de uma fronteira pode ter; cada um é desenhado entre 40 % disto e isto</translation>
    </message>
    <message>
        <source>Random (two per boundary)</source>
        <translation>Aleatórias (duas por fronteira)</translation>
    </message>
    <message>
        <source>Tissue (CT by HU, MR grey-white)</source>
        <translation>Tecidos (TC por HU, RM cinza-branco)</translation>
    </message>
    <message>
        <source>Derivative scale</source>
        <translation>Escala das derivadas</translation>
    </message>
    <message>
        <source>Gradient threshold</source>
        <translation>Limiar do gradiente</translation>
    </message>
    <message>
        <source>|p(v)| below</source>
        <translation>|p(v)| abaixo de</translation>
    </message>
    <message>
        <source>Colours</source>
        <translation>Cores</translation>
    </message>
    <message>
        <source>Opacity from</source>
        <translation>Opacidade de</translation>
    </message>
    <message>
        <source>Opacity to</source>
        <translation>Opacidade até</translation>
    </message>
    <message>
        <source>Triangle width up to</source>
        <translation>Largura do triângulo até</translation>
    </message>
    <message>
        <source>Control points up to</source>
        <translation>Pontos de controle até</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Semente</translation>
    </message>
    <message>
        <source>Analyse</source>
        <translation>Analisar</translation>
    </message>
    <message>
        <source>air</source>
        <translation>ar</translation>
    </message>
    <message>
        <source>lung</source>
        <translation>pulmão</translation>
    </message>
    <message>
        <source>fat</source>
        <translation>gordura</translation>
    </message>
    <message>
        <source>soft tissue</source>
        <translation>tecido mole</translation>
    </message>
    <message>
        <source>dense tissue</source>
        <translation>tecido denso</translation>
    </message>
    <message>
        <source>bone</source>
        <translation>osso</translation>
    </message>
    <message>
        <source>%1 (%2 HU)</source>
        <translation>%1 (%2 HU)</translation>
    </message>
    <message>
        <source>One Kniss triangle per boundary in a 2D TF over value and gradient magnitude</source>
        <translation>Um triângulo de Kniss por fronteira numa TF 2D sobre valor e magnitude do gradiente</translation>
    </message>
    <message>
        <source>Needs the 2D transfer function plugin, which is not loaded</source>
        <translation>Precisa do plugin de função de transferência 2D, que não está carregado</translation>
    </message>
    <message numerus="yes">
        <source>sigma %1 mm (%2 voxels), %n boundar(ies).</source>
        <translation>
            <numerusform>sigma %1 mm (%2 voxels), %n fronteira.</numerusform>
            <numerusform>sigma %1 mm (%2 voxels), %n fronteiras.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: centre %2, interval [%3, %4], between %5 and %6, strength %7</source>
        <translation>%1: centro %2, intervalo [%3, %4], entre %5 e %6, intensidade %7</translation>
    </message>
    <message>
        <source>No boundary found: the data may be constant or very noisy.</source>
        <translation>Nenhuma fronteira encontrada: os dados podem ser constantes ou muito ruidosos.</translation>
    </message>
    <message>
        <source>Computing derivatives and the histogram volume...</source>
        <translation>Calculando derivadas e o volume de histograma...</translation>
    </message>
    <message>
        <source>Boundary analysis</source>
        <translation>Análise de fronteiras</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <source>Generate TF from boundaries</source>
        <translation>Gerar FT a partir das fronteiras</translation>
    </message>
    <message>
        <source>No 2D TF: %1</source>
        <translation>Sem TF 2D: %1</translation>
    </message>
    <message>
        <source>Make 2D TF from boundaries</source>
        <translation>Criar TF 2D a partir das fronteiras</translation>
    </message>
    <message numerus="yes">
        <source>A 2D TF with %n triangle(s), one per boundary.</source>
        <translation>
            <numerusform>Uma TF 2D com %n triângulo, um por fronteira.</numerusform>
            <numerusform>Uma TF 2D com %n triângulos, um por fronteira.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tfd::boundary::BoundaryPlots</name>
    <message>
        <source>Analyse the volume to see its boundaries.</source>
        <translation>Analise o volume para ver suas fronteiras.</translation>
    </message>
    <message>
        <source>v-g histogram, g(v)</source>
        <translation>histograma v-g, g(v)</translation>
    </message>
    <message>
        <source>p(v) with the boundaries; sigma = %1 mm (%2 voxels)</source>
        <translation>p(v) com as fronteiras; sigma = %1 mm (%2 voxels)</translation>
    </message>
    <message>
        <source>value (ticks: materials)</source>
        <translation>valor (marcas: materiais)</translation>
    </message>
</context>
<context>
    <name>tfd::boundary::BoundaryPlugin</name>
    <message>
        <source>Boundary Emphasis</source>
        <translation>Ênfase de fronteiras</translation>
    </message>
</context>
<context>
    <name>tfd::derived</name>
    <message>
        <source>gradient magnitude (field %1, kernel %2 voxels)</source>
        <translation>magnitude do gradiente (campo %1, núcleo de %2 voxels)</translation>
    </message>
    <message>
        <source>second derivative along the gradient (field %1, kernel %2 voxels)</source>
        <translation>segunda derivada ao longo do gradiente (campo %1, núcleo de %2 voxels)</translation>
    </message>
    <message>
        <source>The derivatives of a %1 x %2 x %3 volume need %4 MB, but only %5 MB of memory are free: open a reduced copy of the volume, or close other programs.</source>
        <translation>As derivadas de um volume de %1 x %2 x %3 precisam de %4 MB, mas só há %5 MB de memória livre: abra uma cópia reduzida do volume ou feche outros programas.</translation>
    </message>
    <message>
        <source>occlusion (radius %1 voxels, occupancy: %2)</source>
        <translation>oclusão (raio %1 voxels, ocupação: %2)</translation>
    </message>
    <message>
        <source>occlusion (radius %1 voxels, over a grid coarsened by 2)</source>
        <translation>oclusão (raio de %1 voxels, sobre uma grade reduzida por 2)</translation>
    </message>
</context>
<context>
    <name>tfd::dicom</name>
    <message>
        <source>series %1</source>
        <translation>série %1</translation>
    </message>
    <message>
        <source>its images have another orientation (%1)</source>
        <translation>suas imagens têm outra orientação (%1)</translation>
    </message>
    <message>
        <source>its images have another size (%1 instead of %2)</source>
        <translation>suas imagens têm outro tamanho (%1 em vez de %2)</translation>
    </message>
    <message>
        <source>echo number %1</source>
        <translation>número de eco %1</translation>
    </message>
    <message>
        <source>image type %1</source>
        <translation>tipo de imagem %1</translation>
    </message>
    <message>
        <source>another pixel format (%1)</source>
        <translation>outro formato de pixel (%1)</translation>
    </message>
    <message>
        <source>temporal position</source>
        <translation>posição temporal</translation>
    </message>
    <message>
        <source>trigger time</source>
        <translation>tempo de disparo</translation>
    </message>
    <message>
        <source>acquisition number</source>
        <translation>número de aquisição</translation>
    </message>
    <message>
        <source>no pixel spacing in the header: 1 mm assumed.</source>
        <translation>sem espaçamento de pixel no cabeçalho: assumido 1 mm.</translation>
    </message>
    <message>
        <source>%1 mm between slices %2 and %3 (about %4 missing)</source>
        <translation>%1 mm entre as fatias %2 e %3 (cerca de %4 faltando)</translation>
    </message>
    <message>
        <source>its %1 slices are too sparse for an even grid (%2); resampling would invent %3 of %4 slices.</source>
        <translation>suas %1 fatias são esparsas demais para uma grade regular (%2); reamostrar inventaria %3 de %4 fatias.</translation>
    </message>
    <message>
        <source>uneven spacing</source>
        <translation>espaçamento irregular</translation>
    </message>
    <message>
        <source>missing slices: %1</source>
        <translation>fatias faltando: %1</translation>
    </message>
    <message>
        <source>resampled to an even grid of %1 slices %2 mm apart (linear interpolation along the normal).</source>
        <translation>reamostrado numa grade regular de %1 fatias a %2 mm (interpolação linear ao longo da normal).</translation>
    </message>
    <message>
        <source>gantry tilt of %1 degrees (the header says %2)</source>
        <translation>inclinação do gantry de %1 graus (o cabeçalho diz %2)</translation>
    </message>
    <message>
        <source>gantry tilt of %1 degrees found in the slice positions</source>
        <translation>inclinação do gantry de %1 graus encontrada nas posições das fatias</translation>
    </message>
    <message>
        <source>resampled to an orthogonal grid (each slice shifted in its plane).</source>
        <translation>reamostrado numa grade ortogonal (cada fatia deslocada em seu plano).</translation>
    </message>
    <message>
        <source>MONOCHROME1: low values are white; shown inverted, data kept as stored.</source>
        <translation>MONOCHROME1: valores baixos são brancos; exibido invertido, dados mantidos como armazenados.</translation>
    </message>
    <message>
        <source>colour (%1): opened as luminance with red, green and blue fields.</source>
        <translation>cor (%1): aberto como luminância com campos vermelho, verde e azul.</translation>
    </message>
    <message>
        <source>no slice positions: stacked by instance number and frame.</source>
        <translation>sem posições de fatia: empilhado por número de instância e quadro.</translation>
    </message>
    <message>
        <source>temporal position %1</source>
        <translation>posição temporal %1</translation>
    </message>
    <message>
        <source>trigger time %1 ms</source>
        <translation>tempo de disparo %1 ms</translation>
    </message>
    <message>
        <source>diffusion (b-value and direction)</source>
        <translation>difusão (valor b e direção)</translation>
    </message>
    <message>
        <source>b = %1 s/mm2</source>
        <translation>b = %1 s/mm2</translation>
    </message>
    <message>
        <source>b = %1 s/mm2, direction (%2, %3, %4)</source>
        <translation>b = %1 s/mm2, direção (%2, %3, %4)</translation>
    </message>
    <message>
        <source>acquisition %1</source>
        <translation>aquisição %1</translation>
    </message>
    <message>
        <source>dimension index %1</source>
        <translation>índice de dimensão %1</translation>
    </message>
    <message>
        <source>dimension index %1 = %2</source>
        <translation>índice de dimensão %1 = %2</translation>
    </message>
    <message>
        <source>file</source>
        <translation>arquivo</translation>
    </message>
    <message>
        <source>file %1</source>
        <translation>arquivo %1</translation>
    </message>
    <message>
        <source>instance order %1</source>
        <translation>ordem de instância %1</translation>
    </message>
    <message>
        <source>the order of instance numbers</source>
        <translation>a ordem dos números de instância</translation>
    </message>
    <message>
        <source>uneven slice spacing (from %1 to %2 mm)</source>
        <translation>espaçamento irregular entre fatias (de %1 a %2 mm)</translation>
    </message>
    <message numerus="yes">
        <source>grid grown by %n row(s)</source>
        <translation>
            <numerusform>grade aumentada em %n linha</numerusform>
            <numerusform>grade aumentada em %n linhas</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source> and %n column(s)</source>
        <translation>
            <numerusform> e %n coluna</numerusform>
            <numerusform> e %n colunas</numerusform>
        </translation>
    </message>
    <message>
        <source> to %1 x %2, so no shifted slice is cut off.</source>
        <translation> para %1 x %2, para que nenhuma fatia deslocada seja cortada.</translation>
    </message>
    <message>
        <source>Siemens mosaic: %1 slices of %2 x %3 cut from each %4 x %5 image.</source>
        <translation>Mosaico Siemens: %1 fatias de %2 x %3 recortadas de cada imagem de %4 x %5.</translation>
    </message>
    <message numerus="yes">
        <source>GE epi_pepolar (UserData12 %1): the rows of %n reversed-polarity volume(s) put back in order.</source>
        <translation>
            <numerusform>GE epi_pepolar (UserData12 %1): as linhas de %n volume de polaridade invertida foram reordenadas.</numerusform>
            <numerusform>GE epi_pepolar (UserData12 %1): as linhas de %n volumes de polaridade invertida foram reordenadas.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 of its %2 images share a position with another, and nothing tells them apart (time, trigger, diffusion, acquisition, dimension index, instance order).</source>
        <translation>%1 de suas %2 imagens compartilham uma posição com outra, e nada as distingue (tempo, disparo, difusão, aquisição, índice de dimensão, ordem de instância).</translation>
    </message>
    <message>
        <source>%1 volumes at the same %2 positions, told apart by %3: opened as one field each (%4).</source>
        <translation>%1 volumes nas mesmas %2 posições, distinguidos por %3: abertos como um campo cada (%4).</translation>
    </message>
</context>
<context>
    <name>tfd::dicom::Importer</name>
    <message>
        <source>%1, %2: cannot be opened: %3</source>
        <translation>%1, %2: não pode ser aberto: %3</translation>
    </message>
    <message>
        <source>%1 has no images.</source>
        <translation>%1 não tem imagens.</translation>
    </message>
    <message>
        <source>%1, %2: the headers claim %3 bytes of pixels, more than its %4 files hold (%5 bytes): truncated or lying headers.</source>
        <translation>%1, %2: os cabeçalhos declaram %3 bytes de pixels, mais do que seus %4 arquivos contêm (%5 bytes): cabeçalhos truncados ou falsos.</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>luminance</source>
        <translation>luminância</translation>
    </message>
    <message>
        <source>red</source>
        <translation>vermelho</translation>
    </message>
    <message>
        <source>green</source>
        <translation>verde</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>azul</translation>
    </message>
    <message>
        <source>intensity</source>
        <translation>intensidade</translation>
    </message>
    <message>
        <source>Series %1</source>
        <translation>Série %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1, %2: not enough memory to hold the volume.</source>
        <translation>%1, %2: memória insuficiente para o volume.</translation>
    </message>
    <message>
        <source>no such file or folder.</source>
        <translation>arquivo ou pasta inexistente.</translation>
    </message>
    <message>
        <source>%1: %2 Scanned the folder instead.</source>
        <translation>%1: %2 A pasta foi varrida em seu lugar.</translation>
    </message>
    <message>
        <source>empty file (0 bytes).</source>
        <translation>arquivo vazio (0 bytes).</translation>
    </message>
    <message>
        <source>not a DICOM file.</source>
        <translation>não é um arquivo DICOM.</translation>
    </message>
    <message>
        <source>localizer image (%1) of series %2, left out.</source>
        <translation>imagem localizadora (%1) da série %2, deixada de fora.</translation>
    </message>
    <message>
        <source>image with another orientation than the rest of series %1 (a localizer?), left out.</source>
        <translation>imagem com orientação diferente do resto da série %1 (localizadora?), deixada de fora.</translation>
    </message>
    <message>
        <source>split from series %1: %2.</source>
        <translation>separada da série %1: %2.</translation>
    </message>
    <message>
        <source>%1, %2: there is no volume %3 (it has %4).</source>
        <translation>%1, %2: não há volume %3 (há %4).</translation>
    </message>
    <message>
        <source>%1, %2: a colour series of %3 volumes; open one volume at a time.</source>
        <translation>%1, %2: uma série colorida de %3 volumes; abra um volume por vez.</translation>
    </message>
    <message numerus="yes">
        <source> through %n directory file(s)</source>
        <translation>
            <numerusform> por %n arquivo de diretório</numerusform>
            <numerusform> por %n arquivos de diretório</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 lists no images%2; scanned the folder instead.</source>
        <translation>%1 não lista imagens%2; a pasta foi varrida em seu lugar.</translation>
    </message>
    <message>
        <source>%1 lists %2 files%3, %4 of them missing; scanned the folder instead.</source>
        <translation>%1 lista %2 arquivos%3, %4 deles ausentes; a pasta foi varrida em seu lugar.</translation>
    </message>
    <message>
        <source>%1 lists %2 images%3 but the folder holds %4 DICOM files; scanned the folder instead.</source>
        <translation>%1 lista %2 imagens%3, mas a pasta contém %4 arquivos DICOM; a pasta foi varrida em seu lugar.</translation>
    </message>
    <message>
        <source>%1 lists %2 images%3.</source>
        <translation>%1 lista %2 imagens%3.</translation>
    </message>
    <message>
        <source>its SeriesInstanceUID is shared by series numbers %1: split by series number.</source>
        <translation>seu SeriesInstanceUID é compartilhado pelos números de série %1: separado por número de série.</translation>
    </message>
    <message>
        <source>image types %1 and %2 on slices that do not overlap: one acquisition, kept together.</source>
        <translation>tipos de imagem %1 e %2 em fatias que não se sobrepõem: uma só aquisição, mantida junta.</translation>
    </message>
</context>
<context>
    <name>tfd::dicom::SliceDecoder</name>
    <message>
        <source>%1: the pixels cannot be decoded (%2).</source>
        <translation>%1: os pixels não podem ser decodificados (%2).</translation>
    </message>
    <message>
        <source>%1: the image is %2 x %3, not the %4 x %5 of its series.</source>
        <translation>%1: a imagem tem %2 x %3, não os %4 x %5 de sua série.</translation>
    </message>
    <message>
        <source>%1: frame %2 has fewer pixels than its header states (truncated?).</source>
        <translation>%1: o quadro %2 tem menos pixels do que o cabeçalho declara (truncado?).</translation>
    </message>
    <message>
        <source>%1: the colour pixels cannot be decoded (%2).</source>
        <translation>%1: os pixels coloridos não podem ser decodificados (%2).</translation>
    </message>
    <message>
        <source>%1: cannot be read (%2).</source>
        <translation>%1: não pode ser lido (%2).</translation>
    </message>
    <message>
        <source>%1: truncated: the pixel data holds fewer bytes than the image needs (%2 expected).</source>
        <translation>%1: truncado: os dados de pixel têm menos bytes do que a imagem precisa (%2 esperados).</translation>
    </message>
    <message>
        <source>%1: truncated or unreadable pixel data (%2).</source>
        <translation>%1: dados de pixel truncados ou ilegíveis (%2).</translation>
    </message>
    <message>
        <source>%1: corrupt RLE data (%2).</source>
        <translation>%1: dados RLE corrompidos (%2).</translation>
    </message>
    <message>
        <source>fragment %1 unreadable</source>
        <translation>fragmento %1 ilegível</translation>
    </message>
    <message>
        <source>fragment %1 is shorter than its header</source>
        <translation>fragmento %1 é menor que seu cabeçalho</translation>
    </message>
    <message>
        <source>fragment %1 has %2 segments, the image needs %3</source>
        <translation>fragmento %1 tem %2 segmentos, a imagem precisa de %3</translation>
    </message>
    <message>
        <source>fragment %1: segment %2 starts outside it</source>
        <translation>fragmento %1: o segmento %2 começa fora dele</translation>
    </message>
</context>
<context>
    <name>tfd::dicom::internal</name>
    <message>
        <source>Window %1</source>
        <translation>Janela %1</translation>
    </message>
    <message>
        <source>truncated or corrupt: the file ends inside a data element (%1).</source>
        <translation>truncado ou corrompido: o arquivo termina dentro de um elemento de dados (%1).</translation>
    </message>
    <message>
        <source>not readable as DICOM (%1).</source>
        <translation>ilegível como DICOM (%1).</translation>
    </message>
    <message>
        <source>no image in it (no pixel data).</source>
        <translation>não contém imagem (sem dados de pixel).</translation>
    </message>
    <message>
        <source>no image in it (a %1 object without pixel data).</source>
        <translation>não contém imagem (um objeto %1 sem dados de pixel).</translation>
    </message>
    <message>
        <source>float pixel data (parametric maps) is not supported.</source>
        <translation>dados de pixel em ponto flutuante (mapas paramétricos) não são suportados.</translation>
    </message>
    <message>
        <source>compressed as %1 (%2), which this build&apos;s DCMTK cannot decode%3.</source>
        <translation>comprimido como %1 (%2), que o DCMTK desta compilação não decodifica%3.</translation>
    </message>
    <message>
        <source> (Debian&apos;s DCMTK has no JPEG 2000 decoder)</source>
        <translation> (o DCMTK do Debian não tem decodificador JPEG 2000)</translation>
    </message>
    <message>
        <source>the image has no size (Rows %1, Columns %2).</source>
        <translation>a imagem não tem tamanho (Linhas %1, Colunas %2).</translation>
    </message>
    <message>
        <source>the header is inconsistent (Rows %1, Columns %2, Bits Allocated %3, Bits Stored %4).</source>
        <translation>o cabeçalho é inconsistente (Linhas %1, Colunas %2, Bits alocados %3, Bits armazenados %4).</translation>
    </message>
    <message>
        <source>%1 samples per pixel is not supported (1 or 3).</source>
        <translation>%1 amostras por pixel não é suportado (1 ou 3).</translation>
    </message>
    <message>
        <source>the DICOMDIR cannot be read (%1).</source>
        <translation>o DICOMDIR não pode ser lido (%1).</translation>
    </message>
    <message>
        <source>the DICOMDIR has no directory records.</source>
        <translation>o DICOMDIR não tem registros de diretório.</translation>
    </message>
    <message>
        <source>a directory file (it lists other files, as a DICOMDIR does).</source>
        <translation>um arquivo de diretório (lista outros arquivos, como um DICOMDIR).</translation>
    </message>
    <message>
        <source>the directory file %1 refers back to itself or an upper one.</source>
        <translation>o arquivo de diretório %1 refere-se de volta a si mesmo ou a um superior.</translation>
    </message>
    <message>
        <source>directory files nested more than 16 deep (at %1).</source>
        <translation>arquivos de diretório aninhados a mais de 16 níveis (em %1).</translation>
    </message>
</context>
<context>
    <name>tfd::features</name>
    <message>
        <source>The volume has no field %1 (it has %2).</source>
        <translation>O volume não tem o campo %1 (ele tem %2).</translation>
    </message>
    <message>
        <source>Unknown signature attribute &quot;%1&quot;.</source>
        <translation>Atributo de assinatura desconhecido &quot;%1&quot;.</translation>
    </message>
    <message>
        <source>The signature has no attributes.</source>
        <translation>A assinatura não tem atributos.</translation>
    </message>
    <message>
        <source>The saved map has %1 normalisation ranges for %2 attributes.</source>
        <translation>O mapa salvo tem %1 intervalos de normalização para %2 atributos.</translation>
    </message>
</context>
<context>
    <name>tfd::genetic::GalleryPanel</name>
    <message>
        <source>a child of the genetic operators</source>
        <translation>um filho dos operadores genéticos</translation>
    </message>
    <message>
        <source>emphasises %1</source>
        <translation>destaca %1</translation>
    </message>
    <message>
        <source>; stands for %1 near-duplicates (More Like This shows variations)</source>
        <translation>; representa %1 quase duplicatas (Mais Como Esta mostra variações)</translation>
    </message>
    <message>
        <source>Evolve</source>
        <translation>Evoluir</translation>
    </message>
    <message>
        <source>Boundary Emphasis</source>
        <translation>Ênfase de fronteiras</translation>
    </message>
    <message>
        <source>More Like This</source>
        <translation>Mais Como Esta</translation>
    </message>
    <message>
        <source>Save Picks</source>
        <translation>Salvar Escolhas</translation>
    </message>
    <message>
        <source>Evolve Active TF</source>
        <translation>Evoluir TF Ativa</translation>
    </message>
    <message>
        <source>Back to Gallery</source>
        <translation>Voltar à galeria</translation>
    </message>
    <message>
        <source>Keep as New Tile</source>
        <translation>Manter como Novo Quadro</translation>
    </message>
    <message>
        <source>Fill the gallery from the data&apos;s boundaries (Kindlmann-Durkin): one tile per look</source>
        <translation>Preenche a galeria a partir das fronteiras dos dados (Kindlmann-Durkin): um quadro por aparência</translation>
    </message>
    <message>
        <source>Keep the selected thumbnails as parents and fill the gallery with their children</source>
        <translation>Manter as miniaturas selecionadas como pais e preencher a galeria com seus filhos</translation>
    </message>
    <message>
        <source>Fill the gallery with variations of the selected thumbnail</source>
        <translation>Preenche a galeria com variações da miniatura selecionada</translation>
    </message>
    <message>
        <source>Add the selected thumbnails&apos; TFs to the history tree</source>
        <translation>Adicionar as FTs das miniaturas selecionadas à árvore de histórico</translation>
    </message>
    <message>
        <source>Make the TF in the main view (1D or 2D) the gallery&apos;s parent: a 2D TF&apos;s children fill the gallery</source>
        <translation>Torna a TF da vista principal (1D ou 2D) o pai da galeria: os filhos de uma TF 2D preenchem a galeria</translation>
    </message>
    <message>
        <source>Random: two colours per boundary, so colour jumps there (the thesis). Tissue: CT colours by Hounsfield unit, MR grey to white. A colour map: each material its map colour by value. From the next Boundary Emphasis on.</source>
        <translation>Aleatórias: duas cores por fronteira, então a cor salta ali (a tese). Tecido: cores de TC por unidade Hounsfield, RM de cinza a branco. Um mapa de cores: cada material com a cor do mapa pelo seu valor. A partir da próxima Ênfase de Fronteiras.</translation>
    </message>
    <message>
        <source>%1 px</source>
        <translation>%1 px</translation>
    </message>
    <message>
        <source>The thumbnails&apos; size</source>
        <translation>O tamanho das miniaturas</translation>
    </message>
    <message>
        <source>As the 3D view</source>
        <translation>Como a vista 3D</translation>
    </message>
    <message>
        <source>Anterior</source>
        <translation>Anterior</translation>
    </message>
    <message>
        <source>Posterior</source>
        <translation>Posterior</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Esquerda</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Direita</translation>
    </message>
    <message>
        <source>Superior</source>
        <translation>Superior</translation>
    </message>
    <message>
        <source>Inferior</source>
        <translation>Inferior</translation>
    </message>
    <message>
        <source>The direction the thumbnails look from</source>
        <translation>A direção de onde as miniaturas olham</translation>
    </message>
    <message>
        <source>The random generator&apos;s seed: the same seed, data and picks give the same gallery</source>
        <translation>A semente do gerador aleatório: a mesma semente, dados e escolhas dão a mesma galeria</translation>
    </message>
    <message>
        <source>Tiles in the gallery at most, from the next Boundary Emphasis or Evolve on</source>
        <translation>No máximo este número de quadros na galeria, a partir da próxima Ênfase de Fronteiras ou Evolução</translation>
    </message>
    <message>
        <source>Colours</source>
        <translation>Cores</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Vista</translation>
    </message>
    <message>
        <source>Tiles</source>
        <translation>Quadros</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Tamanho</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Semente</translation>
    </message>
    <message>
        <source>Back to the gallery; its tiles are as they were</source>
        <translation>De volta à galeria; seus quadros estão como estavam</translation>
    </message>
    <message>
        <source>Back to the gallery, with the TF as you edited it added as a new tile</source>
        <translation>De volta à galeria, com a TF como você a editou adicionada como novo quadro</translation>
    </message>
    <message>
        <source>Press &quot;Boundary Emphasis&quot; to fill the gallery.</source>
        <translation>Pressione &quot;Ênfase de fronteiras&quot; para preencher a galeria.</translation>
    </message>
    <message>
        <source>Analysing boundaries...</source>
        <translation>Analisando fronteiras...</translation>
    </message>
    <message>
        <source>Boundary emphasis</source>
        <translation>Ênfase de fronteiras</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message numerus="yes">
        <source>%n boundar(ies) found (sigma %1 mm); one tile per look. Pick parents and press Evolve, or open a tile.</source>
        <translation>
            <numerusform>%n fronteira encontrada (sigma %1 mm); um quadro por aparência. Escolha pais e pressione Evoluir, ou abra um quadro.</numerusform>
            <numerusform>%n fronteiras encontradas (sigma %1 mm); um quadro por aparência. Escolha pais e pressione Evoluir, ou abra um quadro.</numerusform>
        </translation>
    </message>
    <message>
        <source>Pick parents of one kind: 1D tables and 2D widgets do not cross.</source>
        <translation>Escolha pais de um mesmo tipo: tabelas 1D e widgets 2D não se cruzam.</translation>
    </message>
    <message numerus="yes">
        <source>Evolved from %n 2D parent(s).</source>
        <translation>
            <numerusform>Evoluída a partir de %n pai 2D.</numerusform>
            <numerusform>Evoluída a partir de %n pais 2D.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Evolved from %n parent(s).</source>
        <translation>
            <numerusform>Evoluída a partir de %n pai.</numerusform>
            <numerusform>Evoluída a partir de %n pais.</numerusform>
        </translation>
    </message>
    <message>
        <source>Variations of tile %1.</source>
        <translation>Variações do quadro %1.</translation>
    </message>
    <message>
        <source>2D child</source>
        <translation>filho 2D</translation>
    </message>
    <message>
        <source>current TF</source>
        <translation>TF atual</translation>
    </message>
    <message>
        <source>Children of the active 2D TF.</source>
        <translation>Filhos da TF 2D ativa.</translation>
    </message>
    <message numerus="yes">
        <source>Looking at %n candidate(s)...</source>
        <translation>
            <numerusform>Examinando %n candidato...</numerusform>
            <numerusform>Examinando %n candidatos...</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Rendering %n thumbnail(s)...</source>
        <translation>
            <numerusform>Desenhando %n miniatura...</numerusform>
            <numerusform>Desenhando %n miniaturas...</numerusform>
        </translation>
    </message>
    <message>
        <source>Tile %1: %2</source>
        <translation>Quadro %1: %2</translation>
    </message>
    <message>
        <source>Open (Level 2)</source>
        <translation>Abrir (Nível 2)</translation>
    </message>
    <message>
        <source>Save to History</source>
        <translation>Salvar no Histórico</translation>
    </message>
    <message>
        <source>Gallery TF %1 (%2)</source>
        <translation>TF da galeria %1 (%2)</translation>
    </message>
    <message>
        <source>Open gallery TF %1</source>
        <translation>Abrir FT %1 da galeria</translation>
    </message>
    <message>
        <source>Back to the gallery with a new tile</source>
        <translation>De volta à galeria com um novo quadro</translation>
    </message>
    <message>
        <source>Back to the gallery</source>
        <translation>De volta à galeria</translation>
    </message>
    <message>
        <source>Gallery TF %1, refined</source>
        <translation>TF da galeria %1, refinada</translation>
    </message>
    <message>
        <source>Add the edited TF to the gallery</source>
        <translation>Adiciona a TF editada à galeria</translation>
    </message>
    <message>
        <source>Level 2: gallery TF %1 is in the main view. Refine it with the manual editor and boundary emphasis; the other tiles are not affected.</source>
        <translation>Nível 2: a TF %1 da galeria está na vista principal. Refine-a com o editor manual e a ênfase de fronteiras; os outros quadros não são afetados.</translation>
    </message>
    <message>
        <source>Save gallery picks to history</source>
        <translation>Salvar escolhidas da galeria no histórico</translation>
    </message>
    <message>
        <source>air</source>
        <translation>ar</translation>
    </message>
    <message>
        <source>lung</source>
        <translation>pulmão</translation>
    </message>
    <message>
        <source>fat</source>
        <translation>gordura</translation>
    </message>
    <message>
        <source>soft tissue</source>
        <translation>tecido mole</translation>
    </message>
    <message>
        <source>dense tissue</source>
        <translation>tecido denso</translation>
    </message>
    <message>
        <source>bone</source>
        <translation>osso</translation>
    </message>
    <message>
        <source>%1 (%2 to %3 HU)</source>
        <translation>%1 (%2 a %3 HU)</translation>
    </message>
    <message>
        <source>values %1 to %2</source>
        <translation>valores %1 a %2</translation>
    </message>
    <message>
        <source>%1 · %2 %</source>
        <translation>%1 · %2 %</translation>
    </message>
    <message>
        <source>; most visible: %1 (%2 % of what it shows)</source>
        <translation>; mais visível: %1 (%2 % do que mostra)</translation>
    </message>
    <message>
        <source>; Reveal brings %1 forward (%2 % now)</source>
        <translation>; Revelar traz %1 para a frente (%2 % agora)</translation>
    </message>
    <message>
        <source>Reveal</source>
        <translation>Revelar</translation>
    </message>
    <message>
        <source>Open the tile and make %1 visible</source>
        <translation>Abrir a miniatura e tornar %1 visível</translation>
    </message>
    <message>
        <source>inside: %1 · %2 %</source>
        <translation>dentro: %1 · %2 %</translation>
    </message>
    <message>
        <source>, only where it lies inside (away from air: value x occlusion)</source>
        <translation>, só onde está dentro (longe do ar: valor x oclusão)</translation>
    </message>
    <message>
        <source>Level 2: gallery TF %1 (2D) is in the main view. Refine it with the 2D designer; the other tiles are not affected.</source>
        <translation>Nível 2: a FT %1 da galeria (2D) está na vista principal. Refine-a com o designer 2D; as outras miniaturas não são afetadas.</translation>
    </message>
</context>
<context>
    <name>tfd::genetic::GeneticPlugin</name>
    <message>
        <source>Gallery</source>
        <translation>Galeria</translation>
    </message>
</context>
<context>
    <name>tfd::genetic::ThumbnailGrid</name>
    <message>
        <source>rendering...</source>
        <translation>renderizando...</translation>
    </message>
    <message>
        <source>x%1</source>
        <translation>x%1</translation>
    </message>
</context>
<context>
    <name>tfd::gl::GlVolumeRenderer</name>
    <message>
        <source>value texture</source>
        <translation>textura de valores</translation>
    </message>
    <message>
        <source>normal texture</source>
        <translation>textura de normais</translation>
    </message>
    <message>
        <source>attribute texture</source>
        <translation>textura do atributo</translation>
    </message>
    <message>
        <source>per-voxel colour texture</source>
        <translation>textura de cores por voxel</translation>
    </message>
    <message>
        <source>map-coordinate texture</source>
        <translation>textura de coordenadas do mapa</translation>
    </message>
    <message>
        <source>empty-space distance map</source>
        <translation>mapa de distâncias do espaço vazio</translation>
    </message>
    <message>
        <source>renderer&apos;s own words (downsampled or converted)</source>
        <translation>palavras próprias do renderizador (reduzidas ou convertidas)</translation>
    </message>
    <message>
        <source>block value ranges</source>
        <translation>faixas de valores dos blocos</translation>
    </message>
    <message>
        <source>occlusion and shadow grid</source>
        <translation>grade de oclusão e sombras</translation>
    </message>
    <message>
        <source>label texture</source>
        <translation>textura de rótulos</translation>
    </message>
</context>
<context>
    <name>tfd::history::HistoryPlugin</name>
    <message>
        <source>Save Current TF</source>
        <translation>Salvar FT atual</translation>
    </message>
    <message>
        <source>Add the current transfer function and a snapshot under the current node (Ctrl+T)</source>
        <translation>Adiciona a função de transferência atual e uma imagem sob o nó atual (Ctrl+T)</translation>
    </message>
    <message>
        <source>Transfer function saved to the history tree.</source>
        <translation>Função de transferência salva na árvore de histórico.</translation>
    </message>
    <message>
        <source>Delete Branch</source>
        <translation>Excluir ramo</translation>
    </message>
    <message>
        <source>Delete the current node and everything below it (undoable)</source>
        <translation>Exclui o nó atual e tudo abaixo dele (pode ser desfeito)</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Ajustar</translation>
    </message>
    <message>
        <source>History Tree</source>
        <translation>Árvore de histórico</translation>
    </message>
</context>
<context>
    <name>tfd::history::HistoryTreeView</name>
    <message>
        <source>%1
saved %2
Click to restore</source>
        <translation>%1
salva em %2
Clique para restaurar</translation>
    </message>
    <message>
        <source>Transfer function %1</source>
        <translation>Função de transferência %1</translation>
    </message>
</context>
<context>
    <name>tfd::io</name>
    <message>
        <source>%1: truncated: the header promises %2 bytes of voxels, the file holds %3.</source>
        <translation>%1: truncado: o cabeçalho promete %2 bytes de voxels, o arquivo contém %3.</translation>
    </message>
    <message>
        <source>%1: read error (%2).</source>
        <translation>%1: erro de leitura (%2).</translation>
    </message>
    <message>
        <source>%1: cannot start decompression.</source>
        <translation>%1: não foi possível iniciar a descompressão.</translation>
    </message>
    <message>
        <source>%1: the compressed data is corrupt (%2).</source>
        <translation>%1: os dados comprimidos estão corrompidos (%2).</translation>
    </message>
    <message>
        <source>%1: truncated: the compressed data holds %2 of the %3 bytes the header promises.</source>
        <translation>%1: truncado: os dados comprimidos contêm %2 dos %3 bytes que o cabeçalho promete.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: cannot be opened (%2).</source>
        <translation>%1: não pode ser aberto (%2).</translation>
    </message>
    <message>
        <source>%1: not a NRRD file (it does not start with &quot;NRRD000&quot;).</source>
        <translation>%1: não é um arquivo NRRD (não começa com &quot;NRRD000&quot;).</translation>
    </message>
    <message>
        <source>%1: the NRRD header never ends (no blank line before the data).</source>
        <translation>%1: o cabeçalho NRRD não termina (não há linha em branco antes dos dados).</translation>
    </message>
    <message>
        <source>%1: NRRD encoding &quot;%2&quot; is not supported (raw or gzip).</source>
        <translation>%1: a codificação NRRD &quot;%2&quot; não é suportada (raw ou gzip).</translation>
    </message>
    <message>
        <source>%1: NRRD data split over several files is not supported.</source>
        <translation>%1: dados NRRD divididos em vários arquivos não são suportados.</translation>
    </message>
    <message>
        <source>%1: its data file %2 cannot be opened (%3).</source>
        <translation>%1: seu arquivo de dados %2 não pode ser aberto (%3).</translation>
    </message>
    <message>
        <source>%1: not a MetaImage header (no ElementDataFile line).</source>
        <translation>%1: não é um cabeçalho MetaImage (sem linha ElementDataFile).</translation>
    </message>
    <message>
        <source>%1: a %2-dimensional MetaImage; only 3D volumes can be opened.</source>
        <translation>%1: um MetaImage de %2 dimensões; somente volumes 3D podem ser abertos.</translation>
    </message>
    <message>
        <source>%1: MetaImage element type &quot;%2&quot; is not supported.</source>
        <translation>%1: o tipo de elemento MetaImage &quot;%2&quot; não é suportado.</translation>
    </message>
    <message>
        <source>%1: MetaImage with %2 channels; only scalar volumes can be opened.</source>
        <translation>%1: MetaImage com %2 canais; somente volumes escalares podem ser abertos.</translation>
    </message>
    <message>
        <source>%1: MetaImage DimSize must be three positive whole numbers (&quot;%2&quot;).</source>
        <translation>%1: DimSize do MetaImage deve ter três números inteiros positivos (&quot;%2&quot;).</translation>
    </message>
    <message>
        <source>%1: MetaImage data split over several files is not supported.</source>
        <translation>%1: dados MetaImage divididos em vários arquivos não são suportados.</translation>
    </message>
    <message>
        <source>%1: the volume needs %2 MB, but only %3 MB of memory are free.</source>
        <translation>%1: o volume precisa de %2 MB, mas só %3 MB de memória estão livres.</translation>
    </message>
    <message>
        <source>%1: not a readable NIfTI file (the header is missing, truncated or inconsistent).</source>
        <translation>%1: não é um arquivo NIfTI legível (cabeçalho ausente, truncado ou inconsistente).</translation>
    </message>
    <message>
        <source>%1: NIfTI data type %2 (%3) is not supported (8, 16 or 32-bit integers, float or double).</source>
        <translation>%1: o tipo de dado NIfTI %2 (%3) não é suportado (inteiros de 8, 16 ou 32 bits, float ou double).</translation>
    </message>
    <message>
        <source>%1: a %2-dimensional NIfTI image; 3D volumes (or 4D as fields) can be opened.</source>
        <translation>%1: uma imagem NIfTI de %2 dimensões; podem ser abertos volumes 3D (ou 4D como campos).</translation>
    </message>
    <message>
        <source>%1: NIfTI dimension %2 has %3 entries; only 3D and 4D images can be opened.</source>
        <translation>%1: a dimensão NIfTI %2 tem %3 entradas; só imagens 3D e 4D podem ser abertas.</translation>
    </message>
    <message>
        <source>%1: a 4D NIfTI with %2 volumes; at most 64 can be opened as fields.</source>
        <translation>%1: um NIfTI 4D com %2 volumes; no máximo 64 podem ser abertos como campos.</translation>
    </message>
    <message>
        <source>%1: truncated: the header promises %2 bytes of voxels after offset %3, the file holds %4 bytes.</source>
        <translation>%1: truncado: o cabeçalho promete %2 bytes de voxels após o deslocamento %3, o arquivo contém %4 bytes.</translation>
    </message>
    <message>
        <source>%1: the header promises %2 bytes of voxels, more than its %3 compressed bytes can hold.</source>
        <translation>%1: o cabeçalho promete %2 bytes de voxels, mais do que seus %3 bytes comprimidos podem conter.</translation>
    </message>
    <message>
        <source>%1: the voxel data cannot be read (truncated or corrupt).</source>
        <translation>%1: os dados de voxel não podem ser lidos (truncados ou corrompidos).</translation>
    </message>
    <message>
        <source>double-precision data narrowed to float.</source>
        <translation>dados de precisão dupla reduzidos a float.</translation>
    </message>
    <message>
        <source>%1: NIfTI needs one data type for all fields; %2 is %3, %4 is %5.</source>
        <translation>%1: NIfTI precisa de um só tipo de dado para todos os campos; %2 é %3, %4 é %5.</translation>
    </message>
    <message>
        <source>%1: cannot make a NIfTI header.</source>
        <translation>%1: não foi possível criar um cabeçalho NIfTI.</translation>
    </message>
    <message>
        <source>%1: not a NIfTI file name (.nii or .nii.gz).</source>
        <translation>%1: não é um nome de arquivo NIfTI (.nii ou .nii.gz).</translation>
    </message>
    <message>
        <source>%1: cannot be written.</source>
        <translation>%1: não pode ser gravado.</translation>
    </message>
    <message>
        <source>%1: the header promises %2 bytes of voxels, more than %3 compressed bytes can hold.</source>
        <translation>%1: o cabeçalho promete %2 bytes de voxels, mais do que %3 bytes comprimidos podem conter.</translation>
    </message>
    <message>
        <source>%1: a %2-dimensional NRRD; 3D volumes (or 4D, the last axis as fields) can be opened.</source>
        <translation>%1: um NRRD de %2 dimensões; podem ser abertos volumes 3D (ou 4D, o último eixo como campos).</translation>
    </message>
    <message>
        <source>%1: NRRD &quot;sizes&quot; must be %2 positive whole numbers (&quot;%3&quot;).</source>
        <translation>%1: &quot;sizes&quot; do NRRD deve ter %2 números inteiros positivos (&quot;%3&quot;).</translation>
    </message>
    <message>
        <source>%1: a 4D NRRD with %2 entries on its last axis; at most 64 fields can be opened.</source>
        <translation>%1: um NRRD 4D com %2 entradas no último eixo; no máximo 64 campos podem ser abertos.</translation>
    </message>
    <message>
        <source>%1: a header inside gzip data is not supported; give a header size of 0.</source>
        <translation>%1: um cabeçalho dentro de dados gzip não é suportado; dê tamanho de cabeçalho 0.</translation>
    </message>
    <message>
        <source>%1: the header size must be 0 or more bytes (or -1: the voxels end the file).</source>
        <translation>%1: o tamanho do cabeçalho deve ser 0 ou mais bytes (ou -1: os voxels terminam o arquivo).</translation>
    </message>
    <message>
        <source>%1: the file holds %2 bytes, but %3 x %4 x %5 voxels of %6 after a %7-byte header need %8.</source>
        <translation>%1: o arquivo contém %2 bytes, mas %3 x %4 x %5 voxels de %6 após um cabeçalho de %7 bytes precisam de %8.</translation>
    </message>
    <message>
        <source>%1: cannot be written (%2).</source>
        <translation>%1: não pode ser gravado (%2).</translation>
    </message>
    <message>
        <source>%1: the fields have different data types; write them one by one.</source>
        <translation>%1: os campos têm tipos de dados diferentes; grave-os um a um.</translation>
    </message>
    <message>
        <source>%1: MetaImage holds one field here; write a .nrrd or .nii.gz for all %2 fields.</source>
        <translation>%1: MetaImage guarda um só campo aqui; grave um .nrrd ou .nii.gz para todos os %2 campos.</translation>
    </message>
    <message>
        <source>%1: NRRD type &quot;%2&quot; is not supported (8, 16 or 32-bit integers, float or double).</source>
        <translation>%1: o tipo NRRD &quot;%2&quot; não é suportado (inteiros de 8, 16 ou 32 bits, float ou double).</translation>
    </message>
    <message>
        <source>%1: the voxels cannot be compressed.</source>
        <translation>%1: os voxels não podem ser comprimidos.</translation>
    </message>
    <message>
        <source>%1: truncated before its data&apos;s length.</source>
        <translation>%1: truncado antes do comprimento de seus dados.</translation>
    </message>
    <message>
        <source>%1: its data claims %2 bytes where its size needs %3.</source>
        <translation>%1: seus dados declaram %2 bytes onde seu tamanho precisa de %3.</translation>
    </message>
    <message>
        <source>%1: truncated in its compression header.</source>
        <translation>%1: truncado em seu cabeçalho de compressão.</translation>
    </message>
    <message>
        <source>%1: its compression header (%2 blocks of %3 bytes) does not fit its size of %4 bytes.</source>
        <translation>%1: seu cabeçalho de compressão (%2 blocos de %3 bytes) não corresponde ao seu tamanho de %4 bytes.</translation>
    </message>
    <message>
        <source>%1: truncated: %2 of its %3 bytes are there.</source>
        <translation>%1: truncado: %2 de seus %3 bytes estão presentes.</translation>
    </message>
    <message>
        <source>%1: truncated: %2 of its %3 compressed bytes are there.</source>
        <translation>%1: truncado: %2 de seus %3 bytes comprimidos estão presentes.</translation>
    </message>
    <message>
        <source>%1: compressed block %2 is corrupt.</source>
        <translation>%1: o bloco comprimido %2 está corrompido.</translation>
    </message>
    <message>
        <source>%1: its compression header (%2 blocks) does not fit its size of %3 bytes.</source>
        <translation>%1: seu cabeçalho de compressão (%2 blocos) não corresponde ao seu tamanho de %3 bytes.</translation>
    </message>
    <message>
        <source>%1: its AppendedData has no &quot;_&quot; before the data.</source>
        <translation>%1: seu AppendedData não tem &quot;_&quot; antes dos dados.</translation>
    </message>
    <message>
        <source>%1: a VTK XML file of type &quot;%2&quot;; image data (.vti) can be opened.</source>
        <translation>%1: um arquivo VTK XML do tipo &quot;%2&quot;; dados de imagem (.vti) podem ser abertos.</translation>
    </message>
    <message>
        <source>%1: header_type &quot;%2&quot; is not UInt32 or UInt64.</source>
        <translation>%1: header_type &quot;%2&quot; não é UInt32 nem UInt64.</translation>
    </message>
    <message>
        <source>%1: compressed with %2; zlib (vtkZLibDataCompressor) can be read.</source>
        <translation>%1: comprimido com %2; zlib (vtkZLibDataCompressor) pode ser lido.</translation>
    </message>
    <message>
        <source>%1: its WholeExtent &quot;%2&quot; is not six ordered integers.</source>
        <translation>%1: seu WholeExtent &quot;%2&quot; não são seis inteiros ordenados.</translation>
    </message>
    <message>
        <source>%1: a Piece&apos;s Extent &quot;%2&quot; is not six ordered integers.</source>
        <translation>%1: o Extent &quot;%2&quot; de uma Piece não são seis inteiros ordenados.</translation>
    </message>
    <message>
        <source>%1: a Piece&apos;s Extent &quot;%2&quot; lies outside the WholeExtent.</source>
        <translation>%1: o Extent &quot;%2&quot; de uma Piece fica fora do WholeExtent.</translation>
    </message>
    <message>
        <source>%1: array &quot;%2&quot; has the type &quot;%3&quot; (Int8 to Float64 can be read).</source>
        <translation>%1: o array &quot;%2&quot; tem o tipo &quot;%3&quot; (de Int8 a Float64 podem ser lidos).</translation>
    </message>
    <message>
        <source>%1: array &quot;%2&quot; has %3 components (1 to 16 can be read).</source>
        <translation>%1: o array &quot;%2&quot; tem %3 componentes (de 1 a 16 podem ser lidos).</translation>
    </message>
    <message>
        <source>%1: array &quot;%2&quot; has no valid offset into the appended data.</source>
        <translation>%1: o array &quot;%2&quot; não tem um deslocamento válido nos dados anexados.</translation>
    </message>
    <message>
        <source>%1: array &quot;%2&quot; has the format &quot;%3&quot; (ascii, binary or appended).</source>
        <translation>%1: o array &quot;%2&quot; tem o formato &quot;%3&quot; (ascii, binary ou appended).</translation>
    </message>
    <message>
        <source>%1: not a VTK XML file (XML error at line %2: %3).</source>
        <translation>%1: não é um arquivo VTK XML (erro de XML na linha %2: %3).</translation>
    </message>
    <message>
        <source>%1: not VTK XML image data (no VTKFile of type ImageData).</source>
        <translation>%1: não são dados de imagem VTK XML (nenhum VTKFile do tipo ImageData).</translation>
    </message>
    <message>
        <source>%1: it holds no point data to show.</source>
        <translation>%1: não contém dados de pontos para exibir.</translation>
    </message>
    <message>
        <source>%1, array &quot;%2&quot;</source>
        <translation>%1, array &quot;%2&quot;</translation>
    </message>
    <message>
        <source>%1: its pieces disagree on its number of components.</source>
        <translation>%1: suas partes discordam quanto ao número de componentes.</translation>
    </message>
    <message>
        <source>%1: %2 numbers where its size needs %3.</source>
        <translation>%1: %2 números onde seu tamanho precisa de %3.</translation>
    </message>
    <message>
        <source>%1: it refers to appended data the file does not have.</source>
        <translation>%1: refere-se a dados anexados que o arquivo não tem.</translation>
    </message>
    <message>
        <source>%1: its offset %2 lies beyond the appended data.</source>
        <translation>%1: seu deslocamento %2 fica além dos dados anexados.</translation>
    </message>
    <message>
        <source>%1: appended data of encoding &quot;%2&quot; (raw or base64).</source>
        <translation>%1: dados anexados com codificação &quot;%2&quot; (raw ou base64).</translation>
    </message>
    <message>
        <source>%1: its Origin and Spacing must be three numbers each.</source>
        <translation>%1: sua Origin e seu Spacing devem ter três números cada.</translation>
    </message>
    <message>
        <source>64-bit data narrowed to float.</source>
        <translation>dados de 64 bits reduzidos para float.</translation>
    </message>
    <message>
        <source>%1: the file ends inside its header.</source>
        <translation>%1: o arquivo termina dentro de seu cabeçalho.</translation>
    </message>
    <message>
        <source>%1: not a legacy VTK file (no &quot;# vtk DataFile&quot; line).</source>
        <translation>%1: não é um arquivo VTK legado (sem a linha &quot;# vtk DataFile&quot;).</translation>
    </message>
    <message>
        <source>%1: neither ASCII nor BINARY (&quot;%2&quot;).</source>
        <translation>%1: nem ASCII nem BINARY (&quot;%2&quot;).</translation>
    </message>
    <message>
        <source>%1: a legacy VTK &quot;%2&quot;; STRUCTURED_POINTS can be opened.</source>
        <translation>%1: um VTK legado &quot;%2&quot;; STRUCTURED_POINTS pode ser aberto.</translation>
    </message>
    <message>
        <source>%1: it holds cell data only; point data can be opened.</source>
        <translation>%1: contém apenas dados de células; dados de pontos podem ser abertos.</translation>
    </message>
    <message>
        <source>%1: its DIMENSIONS are not three positive integers.</source>
        <translation>%1: suas DIMENSIONS não são três inteiros positivos.</translation>
    </message>
    <message>
        <source>%1: POINT_DATA %2 where DIMENSIONS give %3 points.</source>
        <translation>%1: POINT_DATA %2 onde DIMENSIONS dão %3 pontos.</translation>
    </message>
    <message>
        <source>%1, array &quot;%2&quot;: truncated: %3 of its %4 bytes are there.</source>
        <translation>%1, array &quot;%2&quot;: truncado: %3 de seus %4 bytes estão presentes.</translation>
    </message>
    <message>
        <source>%1, array &quot;%2&quot;: %3 numbers where its size needs %4.</source>
        <translation>%1, array &quot;%2&quot;: %3 números onde seu tamanho precisa de %4.</translation>
    </message>
    <message>
        <source>%1: SCALARS &quot;%2&quot; of type &quot;%3&quot; cannot be read.</source>
        <translation>%1: SCALARS &quot;%2&quot; do tipo &quot;%3&quot; não pode ser lido.</translation>
    </message>
    <message>
        <source>%1: FIELD array line &quot;%2&quot; is not NAME COMPONENTS TUPLES TYPE.</source>
        <translation>%1: a linha de array FIELD &quot;%2&quot; não é NOME COMPONENTES TUPLAS TIPO.</translation>
    </message>
    <message>
        <source>%1, array &quot;%2&quot;: %3 tuples where the grid has %4 points.</source>
        <translation>%1, array &quot;%2&quot;: %3 tuplas onde a grade tem %4 pontos.</translation>
    </message>
    <message>
        <source>%1: %2 &quot;%3&quot; of type &quot;%4&quot; cannot be read.</source>
        <translation>%1: %2 &quot;%3&quot; do tipo &quot;%4&quot; não pode ser lido.</translation>
    </message>
    <message>
        <source>%1: unexpected &quot;%2&quot; in its point data.</source>
        <translation>%1: &quot;%2&quot; inesperado em seus dados de pontos.</translation>
    </message>
    <message>
        <source>%1: its SPACING and ORIGIN must be three numbers each.</source>
        <translation>%1: seu SPACING e sua ORIGIN devem ter três números cada.</translation>
    </message>
    <message>
        <source>%1: compression failed.</source>
        <translation>%1: a compressão falhou.</translation>
    </message>
    <message>
        <source>%1: a reduced copy streams one field of 8 to 32-bit integers or float; this volume has %2.</source>
        <translation>%1: uma cópia reduzida lê em fluxo um campo de inteiros de 8 a 32 bits ou float; este volume tem %2.</translation>
    </message>
    <message>
        <source>double values</source>
        <translation>valores double</translation>
    </message>
    <message>
        <source>%1 fields</source>
        <translation>%1 campos</translation>
    </message>
    <message>
        <source>%1: truncated: the file ends before the voxels the header promises.</source>
        <translation>%1: truncado: o arquivo termina antes dos voxels que o cabeçalho promete.</translation>
    </message>
    <message>
        <source>%1: truncated: the compressed data ends before the voxels the header promises.</source>
        <translation>%1: truncado: os dados comprimidos terminam antes dos voxels que o cabeçalho promete.</translation>
    </message>
    <message>
        <source>%1: a reduced copy streams one scalar array of 8 to 32-bit values, appended raw and uncompressed; this file has %2.</source>
        <translation>%1: uma cópia reduzida lê em fluxo um array escalar de valores de 8 a 32 bits, anexado bruto e sem compressão; este arquivo tem %2.</translation>
    </message>
    <message>
        <source>no appended data</source>
        <translation>nenhum dado anexado</translation>
    </message>
    <message>
        <source>%1 arrays or pieces</source>
        <translation>%1 arrays ou peças</translation>
    </message>
    <message>
        <source>%1 data</source>
        <translation>dados %1</translation>
    </message>
    <message>
        <source>compressed data</source>
        <translation>dados comprimidos</translation>
    </message>
    <message>
        <source>%1 components</source>
        <translation>%1 componentes</translation>
    </message>
    <message>
        <source>64-bit values</source>
        <translation>valores de 64 bits</translation>
    </message>
    <message>
        <source>a piece smaller than the image</source>
        <translation>uma peça menor que a imagem</translation>
    </message>
    <message>
        <source>%1: truncated: the file ends before the %2 bytes of array &quot;%3&quot;.</source>
        <translation>%1: truncado: o arquivo termina antes dos %2 bytes do array &quot;%3&quot;.</translation>
    </message>
    <message>
        <source>%1: array &quot;%2&quot; says it holds %3 bytes; its size needs %4.</source>
        <translation>%1: o array &quot;%2&quot; diz conter %3 bytes; seu tamanho precisa de %4.</translation>
    </message>
    <message>
        <source>%1: the sub-volume %2..%3, %4..%5, %6..%7 of its %8 x %9 x %10 voxels, read from the file%11.</source>
        <translation>%1: o subvolume %2..%3, %4..%5, %6..%7 dos seus %8 x %9 x %10 voxels, lido do arquivo%11.</translation>
    </message>
    <message>
        <source>, every %1 x %1 x %1 block averaged</source>
        <translation>, cada bloco de %1 x %1 x %1 pela média</translation>
    </message>
    <message>
        <source> at full resolution</source>
        <translation> em resolução total</translation>
    </message>
    <message>
        <source>%1 is %2 x %3 x %4 voxels, more than this machine&apos;s free memory holds (or a reduced copy was asked for): opened as a reduced copy, every %5 x %5 x %5 block averaged (%6 x %7 x %8). Design on it; to see a part at full resolution, draw the crop box around it and press Crop to Box: the box is read again from the file. Export to ParaView points ParaView at the full-resolution file.</source>
        <translation>%1 tem %2 x %3 x %4 voxels, mais do que a memória livre desta máquina comporta (ou foi pedida uma cópia reduzida): aberto como cópia reduzida, cada bloco de %5 x %5 x %5 pela média (%6 x %7 x %8). Projete sobre ela; para ver uma parte em resolução total, desenhe a caixa de recorte em volta dela e clique em Recortar à caixa: a caixa é lida de novo do arquivo. Exportar para o ParaView aponta o ParaView para o arquivo em resolução total.</translation>
    </message>
</context>
<context>
    <name>tfd::labels::LabelMapIO</name>
    <message>
        <source>The label map %1 %2</source>
        <translation>O mapa de rótulos %1 %2</translation>
    </message>
    <message>
        <source>does not exist.</source>
        <translation>não existe.</translation>
    </message>
    <message>
        <source>is too large to read whole into the free memory.</source>
        <translation>é grande demais para ser lido inteiro na memória livre.</translation>
    </message>
    <message>
        <source>holds fractional values beyond [0, 1]: labels are integers.</source>
        <translation>contém valores fracionários fora de [0, 1]: rótulos são inteiros.</translation>
    </message>
    <message>
        <source>holds the label %1 at voxel %2: labels are 0 to 65535.</source>
        <translation>contém o rótulo %1 no voxel %2: rótulos vão de 0 a 65535.</translation>
    </message>
    <message>
        <source>was not read: cancelled.</source>
        <translation>não foi lido: cancelado.</translation>
    </message>
    <message>
        <source>does not overlap the image (labels: %1; image: %2).</source>
        <translation>não se sobrepõe à imagem (rótulos: %1; imagem: %2).</translation>
    </message>
    <message>
        <source>Label %1</source>
        <translation>Rótulo %1</translation>
    </message>
    <message>
        <source>The label map is not on the image&apos;s grid: %1 was not written.</source>
        <translation>O mapa de rótulos não está na grade da imagem: %1 não foi gravado.</translation>
    </message>
    <message>
        <source>%1 could not be read back to add its segments: %2</source>
        <translation>%1 não pôde ser relido para acrescentar seus segmentos: %2</translation>
    </message>
    <message>
        <source>%1 has no NRRD header end.</source>
        <translation>%1 não tem fim de cabeçalho NRRD.</translation>
    </message>
    <message>
        <source>%1 could not be written: %2</source>
        <translation>%1 não pôde ser gravado: %2</translation>
    </message>
    <message>
        <source>%1: a probability is written as a fractional DICOM Segmentation, a .dcm file.</source>
        <translation>%1: uma probabilidade é gravada como uma Segmentação DICOM fracionária, um arquivo .dcm.</translation>
    </message>
    <message>
        <source>The probability is not on the image&apos;s grid: %1 was not written.</source>
        <translation>A probabilidade não está na grade da imagem: %1 não foi gravado.</translation>
    </message>
</context>
<context>
    <name>tfd::labels::LabelMapTransferFunction</name>
    <message>
        <source>no label map is open (Labels panel: Open label map)</source>
        <translation>nenhum mapa de rótulos está aberto (painel Rótulos: Abrir mapa de rótulos)</translation>
    </message>
    <message>
        <source>the volume has no field %1</source>
        <translation>o volume não tem o campo %1</translation>
    </message>
    <message>
        <source>the label surface is not computed yet</source>
        <translation>a superfície dos rótulos ainda não foi calculada</translation>
    </message>
    <message>
        <source>A label-map TF&apos;s label has the value %1: labels are 1 to 65535.</source>
        <translation>Um rótulo da FT de mapa de rótulos tem o valor %1: rótulos vão de 1 a 65535.</translation>
    </message>
    <message>
        <source>Label %1</source>
        <translation>Rótulo %1</translation>
    </message>
    <message>
        <source>Label %1&apos;s colour &quot;%2&quot; is not a colour.</source>
        <translation>A cor &quot;%2&quot; do rótulo %1 não é uma cor.</translation>
    </message>
    <message>
        <source>Label %1&apos;s TF: %2</source>
        <translation>FT do rótulo %1: %2</translation>
    </message>
</context>
<context>
    <name>tfd::labels::LabelsPanel</name>
    <message>
        <source>Open label map...</source>
        <translation>Abrir mapa de rótulos...</translation>
    </message>
    <message>
        <source>Save...</source>
        <translation>Salvar...</translation>
    </message>
    <message>
        <source>No label map. Open one, or save a painted classification as a label in the Paint panel.</source>
        <translation>Nenhum mapa de rótulos. Abra um, ou salve uma classificação pintada como rótulo no painel Pintar.</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Rótulo</translation>
    </message>
    <message>
        <source>Voxels</source>
        <translation>Voxels</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Opacidade</translation>
    </message>
    <message>
        <source>Tick a label to show it; its colour, opacity and values below.</source>
        <translation>Marque um rótulo para mostrá-lo; sua cor, opacidade e valores abaixo.</translation>
    </message>
    <message>
        <source>Colour:</source>
        <translation>Cor:</translation>
    </message>
    <message>
        <source>Opacity:</source>
        <translation>Opacidade:</translation>
    </message>
    <message>
        <source>Inside the label, colour and opacity from a 1D TF over the image&apos;s values (times the label&apos;s opacity), or the label&apos;s solid colour.</source>
        <translation>Dentro do rótulo, cor e opacidade de uma FT 1D sobre os valores da imagem (vezes a opacidade do rótulo), ou a cor sólida do rótulo.</translation>
    </message>
    <message>
        <source>Values inside:</source>
        <translation>Valores dentro:</translation>
    </message>
    <message>
        <source>Show all</source>
        <translation>Mostrar todos</translation>
    </message>
    <message>
        <source>Hide all</source>
        <translation>Ocultar todos</translation>
    </message>
    <message>
        <source>Show the labels on the slices</source>
        <translation>Mostrar os rótulos nos cortes</translation>
    </message>
    <message>
        <source>Open Label Map</source>
        <translation>Abrir mapa de rótulos</translation>
    </message>
    <message>
        <source>Save Label Map</source>
        <translation>Salvar mapa de rótulos</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>%1 salvo.</translation>
    </message>
    <message>
        <source>Label Colour</source>
        <translation>Cor do rótulo</translation>
    </message>
    <message>
        <source>Show all labels</source>
        <translation>Mostrar todos os rótulos</translation>
    </message>
    <message>
        <source>Hide all labels</source>
        <translation>Ocultar todos os rótulos</translation>
    </message>
    <message>
        <source>Solid colour</source>
        <translation>Cor sólida</translation>
    </message>
    <message>
        <source>1 label from %1.</source>
        <translation>1 rótulo de %1.</translation>
    </message>
    <message>
        <source>%1 labels from %2.</source>
        <translation>%1 rótulos de %2.</translation>
    </message>
    <message>
        <source>Add labels</source>
        <translation>Acrescentar rótulos</translation>
    </message>
    <message>
        <source>Show a label</source>
        <translation>Mostrar um rótulo</translation>
    </message>
    <message>
        <source>Hide a label</source>
        <translation>Ocultar um rótulo</translation>
    </message>
    <message>
        <source>Label colour</source>
        <translation>Cor do rótulo</translation>
    </message>
    <message>
        <source>Label opacity</source>
        <translation>Opacidade do rótulo</translation>
    </message>
    <message>
        <source>Label values</source>
        <translation>Valores do rótulo</translation>
    </message>
    <message>
        <source>Reading %1...</source>
        <translation>Lendo %1...</translation>
    </message>
    <message>
        <source>Open the label map %1</source>
        <translation>Abrir o mapa de rótulos %1</translation>
    </message>
    <message>
        <source>Open a label map</source>
        <translation>Abrir um mapa de rótulos</translation>
    </message>
    <message>
        <source>There is no label map to save.</source>
        <translation>Não há mapa de rótulos para salvar.</translation>
    </message>
    <message>
        <source>A 3D Slicer segmentation (.seg.nrrd), a DICOM Segmentation (binary or fractional), or a NIfTI, NRRD or MetaImage volume of integer labels (TotalSegmentator, nnU-Net), or a classification&apos;s probability (labelled above 0.5).</source>
        <translation>Uma segmentação do 3D Slicer (.seg.nrrd), uma Segmentação DICOM (binária ou fracionária), ou um volume NIfTI, NRRD ou MetaImage de rótulos inteiros (TotalSegmentator, nnU-Net), ou a probabilidade de uma classificação (rotulada acima de 0,5).</translation>
    </message>
    <message>
        <source>Save the label map as a .seg.nrrd (3D Slicer opens it as a segmentation) or a binary DICOM Segmentation (.dcm), with each label&apos;s name and colour.</source>
        <translation>Salvar o mapa de rótulos como .seg.nrrd (o 3D Slicer o abre como segmentação) ou como Segmentação DICOM binária (.dcm), com o nome e a cor de cada rótulo.</translation>
    </message>
    <message>
        <source>Label maps (*.seg.nrrd *.nrrd *.nhdr *.nii *.nii.gz *.mha *.mhd *.dcm);;All files (*)</source>
        <translation>Mapas de rótulos (*.seg.nrrd *.nrrd *.nhdr *.nii *.nii.gz *.mha *.mhd *.dcm);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Segmentation (*.seg.nrrd);;DICOM Segmentation (*.dcm)</source>
        <translation>Segmentação (*.seg.nrrd);;Segmentação DICOM (*.dcm)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>A TF for the Values inside the Label</source>
        <translation>Uma TF para os valores dentro do rótulo</translation>
    </message>
    <message>
        <source>its own TF</source>
        <translation>sua própria TF</translation>
    </message>
    <message>
        <source>From a TF file...</source>
        <translation>De um arquivo de TF...</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>there is no label %1 to give it to.</source>
        <translation>não há rótulo %1 para recebê-la.</translation>
    </message>
    <message>
        <source>no TF format claims this file name.</source>
        <translation>nenhum formato de TF reconhece este nome de arquivo.</translation>
    </message>
    <message>
        <source>a %1 TF is not a 1D TF over the image&apos;s values.</source>
        <translation>uma TF %1 não é uma TF 1D sobre os valores da imagem.</translation>
    </message>
    <message>
        <source>Label %1 draws the values inside it through %2.</source>
        <translation>O rótulo %1 desenha os valores dentro dele por meio de %2.</translation>
    </message>
</context>
<context>
    <name>tfd::labels::LabelsPlugin</name>
    <message>
        <source>Labels</source>
        <translation>Rótulos</translation>
    </message>
</context>
<context>
    <name>tfd::labels::detail</name>
    <message>
        <source>The label map %1 %2</source>
        <translation>O mapa de rótulos %1 %2</translation>
    </message>
    <message>
        <source>is not a DICOM segmentation DCMTK reads (%1).</source>
        <translation>não é uma segmentação DICOM que o DCMTK leia (%1).</translation>
    </message>
    <message>
        <source>has no rows and columns.</source>
        <translation>não tem linhas e colunas.</translation>
    </message>
    <message>
        <source>has a frame (%1) without its plane position, orientation, pixel spacing or segment number.</source>
        <translation>tem um quadro (%1) sem posição do plano, orientação, espaçamento dos pixels ou número de segmento.</translation>
    </message>
    <message>
        <source>has no pixel data for frame %1.</source>
        <translation>não tem dados de pixel para o quadro %1.</translation>
    </message>
    <message>
        <source>has a frame (%1) shorter than its %2 x %3 pixels.</source>
        <translation>tem um quadro (%1) menor que seus %2 x %3 pixels.</translation>
    </message>
    <message>
        <source>does not overlap the image: none of its %1 segmented pixels lies in the image&apos;s grid.</source>
        <translation>não se sobrepõe à imagem: nenhum dos seus %1 pixels segmentados está na grade da imagem.</translation>
    </message>
    <message>
        <source>Segment %1</source>
        <translation>Segmento %1</translation>
    </message>
    <message>
        <source>%1 could not be written: %2</source>
        <translation>%1 não pôde ser gravado: %2</translation>
    </message>
    <message>
        <source>the slices are larger than DICOM&apos;s 65535 pixels</source>
        <translation>os cortes são maiores que os 65535 pixels do DICOM</translation>
    </message>
    <message>
        <source>segment %1 could not be added</source>
        <translation>o segmento %1 não pôde ser acrescentado</translation>
    </message>
    <message>
        <source>belongs to another frame of reference (%1) than the image (%2): it was made on another scan, or the image was registered since.</source>
        <translation>pertence a outro referencial (%1) que a imagem (%2): foi feita em outro exame, ou a imagem foi registrada depois.</translation>
    </message>
    <message>
        <source>the probability is not on the image&apos;s grid</source>
        <translation>a probabilidade não está na grade da imagem</translation>
    </message>
    <message>
        <source>the segment could not be added</source>
        <translation>o segmento não pôde ser adicionado</translation>
    </message>
</context>
<context>
    <name>tfd::manual::ManualEditorPanel</name>
    <message>
        <source>Points</source>
        <translation>Pontos</translation>
    </message>
    <message>
        <source>Add, move and remove control points</source>
        <translation>Adicionar, mover e remover pontos de controle</translation>
    </message>
    <message>
        <source>Draw</source>
        <translation>Desenhar</translation>
    </message>
    <message>
        <source>Draw the opacity curve with the mouse</source>
        <translation>Desenhar a curva de opacidade com o mouse</translation>
    </message>
    <message>
        <source>Log histogram</source>
        <translation>Histograma log</translation>
    </message>
    <message>
        <source>Fit data</source>
        <translation>Ajustar aos dados</translation>
    </message>
    <message>
        <source>Zoom to the values that hold 99.8% of the voxels</source>
        <translation>Ampliar para os valores que contêm 99,8% dos voxels</translation>
    </message>
    <message>
        <source>Fit window</source>
        <translation>Ajustar à janela</translation>
    </message>
    <message>
        <source>Show the transfer function&apos;s whole range</source>
        <translation>Mostrar todo o intervalo da função de transferência</translation>
    </message>
    <message>
        <source>Shape</source>
        <translation>Forma</translation>
    </message>
    <message>
        <source>Insert a shape over the selected interval (or the middle of the view)</source>
        <translation>Inserir uma forma sobre o intervalo selecionado (ou o meio da vista)</translation>
    </message>
    <message>
        <source>Triangle</source>
        <translation>Triângulo</translation>
    </message>
    <message>
        <source>Trapezoid</source>
        <translation>Trapézio</translation>
    </message>
    <message>
        <source>Ramp</source>
        <translation>Rampa</translation>
    </message>
    <message>
        <source>Gaussian</source>
        <translation>Gaussiana</translation>
    </message>
    <message>
        <source>Paint...</source>
        <translation>Pintar...</translation>
    </message>
    <message>
        <source>Paint the selected interval with a colour (full at its centre, fading to its ends)</source>
        <translation>Pintar o intervalo selecionado com uma cor (plena no centro, esmaecendo nas pontas)</translation>
    </message>
    <message>
        <source>Interval Colour</source>
        <translation>Cor do intervalo</translation>
    </message>
    <message>
        <source>Factor for the interval&apos;s opacities (Up/Down keys in the plot scale by 1.1)</source>
        <translation>Fator para as opacidades do intervalo (as setas para cima/baixo no gráfico escalam por 1,1)</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Escalar</translation>
    </message>
    <message>
        <source>Apply a preset transfer function</source>
        <translation>Aplicar uma função de transferência predefinida</translation>
    </message>
    <message>
        <source>Colour of the selected point</source>
        <translation>Cor do ponto selecionado</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Opacidade</translation>
    </message>
    <message>
        <source>Control Point Colour</source>
        <translation>Cor do ponto de controle</translation>
    </message>
    <message>
        <source>Colour map &quot;%1&quot;</source>
        <translation>Mapa de cores &quot;%1&quot;</translation>
    </message>
    <message>
        <source>Apply preset &quot;%1&quot;</source>
        <translation>Aplicar predefinição &quot;%1&quot;</translation>
    </message>
    <message>
        <source>Presets...</source>
        <translation>Predefinições...</translation>
    </message>
    <message>
        <source>from ParaView 5.11&apos;s presets</source>
        <translation>dos presets do ParaView 5.11</translation>
    </message>
    <message>
        <source>by %1, from ParaView 5.11&apos;s presets</source>
        <translation>de %1, dos presets do ParaView 5.11</translation>
    </message>
    <message>
        <source>; licence %1</source>
        <translation>; licença %1</translation>
    </message>
    <message>
        <source>Recolour the transfer function with %1 (%2), keeping its opacity</source>
        <translation>Recolorir a função de transferência com %1 (%2), mantendo sua opacidade</translation>
    </message>
    <message>
        <source>Visibility</source>
        <translation>Visibilidade</translation>
    </message>
    <message>
        <source>Show what each value adds to the 3D view (its visibility histogram, orange)</source>
        <translation>Mostrar o que cada valor acrescenta à vista 3D (seu histograma de visibilidade, laranja)</translation>
    </message>
    <message>
        <source>Make visible</source>
        <translation>Tornar visível</translation>
    </message>
    <message>
        <source>Lower what hides the selected interval in the 3D view (the Visibility designer)</source>
        <translation>Baixar o que esconde o intervalo selecionado na vista 3D (o editor de Visibilidade)</translation>
    </message>
</context>
<context>
    <name>tfd::manual::ManualEditorPlugin</name>
    <message>
        <source>Transfer Function</source>
        <translation>Função de transferência</translation>
    </message>
</context>
<context>
    <name>tfd::manual::TransferFunctionPlot</name>
    <message>
        <source>Points mode: click adds a point, drag moves it, double-click picks its colour, right-click removes it.
Draw mode: drag to draw the opacity.
Right-drag: select an interval (Up/Down scale its opacity).
Wheel: zoom · Middle or Alt+drag: pan</source>
        <translation>Modo pontos: clique adiciona um ponto, arrastar o move, clique duplo escolhe sua cor, botão direito o remove.
Modo desenho: arraste para desenhar a opacidade.
Arrastar com o botão direito: seleciona um intervalo (setas para cima/baixo escalam sua opacidade).
Roda: zoom · Botão do meio ou Alt+arrastar: deslocar</translation>
    </message>
    <message>
        <source>Raise opacity at probed value</source>
        <translation>Aumentar a opacidade no valor sondado</translation>
    </message>
    <message>
        <source>Paint interval</source>
        <translation>Pintar intervalo</translation>
    </message>
    <message>
        <source>Scale interval opacity</source>
        <translation>Escalar a opacidade do intervalo</translation>
    </message>
    <message>
        <source>Insert shape</source>
        <translation>Inserir forma</translation>
    </message>
    <message>
        <source>Edit control point</source>
        <translation>Editar ponto de controle</translation>
    </message>
    <message>
        <source>The active transfer function is not one-dimensional.</source>
        <translation>A função de transferência ativa não é unidimensional.</translation>
    </message>
    <message>
        <source>Draw</source>
        <translation>Desenhar</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Pontos</translation>
    </message>
    <message>
        <source>Remove control point</source>
        <translation>Remover ponto de controle</translation>
    </message>
    <message>
        <source>Draw opacity</source>
        <translation>Desenhar opacidade</translation>
    </message>
    <message>
        <source>Add control point</source>
        <translation>Adicionar ponto de controle</translation>
    </message>
    <message>
        <source> HU</source>
        <translation> HU</translation>
    </message>
    <message>
        <source>value %1%2, opacity %3 (TF %4)</source>
        <translation>valor %1%2, opacidade %3 (FT %4)</translation>
    </message>
    <message>
        <source>Move control point</source>
        <translation>Mover ponto de controle</translation>
    </message>
    <message>
        <source>Control Point Colour</source>
        <translation>Cor do ponto de controle</translation>
    </message>
    <message>
        <source>orange: visibility in the view</source>
        <translation>laranja: visibilidade na vista</translation>
    </message>
    <message>
        <source>green: this pixel&apos;s ray</source>
        <translation>verde: o raio deste pixel</translation>
    </message>
    <message>
        <source>, visibility %1 % of the view in this bin</source>
        <translation>, visibilidade %1 % da vista neste intervalo</translation>
    </message>
</context>
<context>
    <name>tfd::paint</name>
    <message>
        <source>the 2D designer is not loaded</source>
        <translation>o designer 2D não está carregado</translation>
    </message>
    <message>
        <source>Paint both what to keep and what to hide before training (%1 kept, %2 hidden voxels).</source>
        <translation>Pinte o que manter e o que ocultar antes de treinar (%1 voxels mantidos, %2 ocultos).</translation>
    </message>
    <message>
        <source>The classifier reads %1 features; these voxels have %2.</source>
        <translation>O classificador lê %1 atributos; estes voxels têm %2.</translation>
    </message>
    <message>
        <source>keep probability (painted classification)</source>
        <translation>probabilidade de manter (classificação pintada)</translation>
    </message>
</context>
<context>
    <name>tfd::paint::ClassifierModel</name>
    <message>
        <source>The classifier is damaged: its weights, means or ranges do not fit its %1 features.</source>
        <translation>O classificador está danificado: seus pesos, médias ou intervalos não correspondem aos seus %1 atributos.</translation>
    </message>
</context>
<context>
    <name>tfd::paint::ClassifierTransferFunction</name>
    <message>
        <source>the voxels are not classified yet</source>
        <translation>os voxels ainda não foram classificados</translation>
    </message>
    <message>
        <source>keep probability</source>
        <translation>probabilidade de manter</translation>
    </message>
    <message>
        <source>The classifier TF&apos;s colour &quot;%1&quot; is not a colour.</source>
        <translation>A cor &quot;%1&quot; da FT do classificador não é uma cor.</translation>
    </message>
</context>
<context>
    <name>tfd::paint::PaintPanel</name>
    <message>
        <source>Paint what to keep and what to hide on the slices; a classifier learns the difference from the painted voxels&apos; features and shows every voxel like the kept ones.</source>
        <translation>Pinte nos cortes o que manter e o que ocultar; um classificador aprende a diferença pelos atributos dos voxels pintados e mostra todo voxel parecido com os mantidos.</translation>
    </message>
    <message>
        <source>Keep</source>
        <translation>Manter</translation>
    </message>
    <message>
        <source>Paint voxels to keep (left drag on a slice; Ctrl+wheel resizes)</source>
        <translation>Pintar voxels a manter (arrastar com o botão esquerdo num corte; Ctrl+roda muda o tamanho)</translation>
    </message>
    <message>
        <source>Hide</source>
        <translation>Ocultar</translation>
    </message>
    <message>
        <source>Paint voxels to hide</source>
        <translation>Pintar voxels a ocultar</translation>
    </message>
    <message>
        <source>Erase</source>
        <translation>Apagar</translation>
    </message>
    <message>
        <source>Erase strokes under the brush</source>
        <translation>Apagar os traços sob o pincel</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Brush radius</source>
        <translation>Raio do pincel</translation>
    </message>
    <message>
        <source>Painted</source>
        <translation>Pintado</translation>
    </message>
    <message>
        <source>The colour the kept voxels render in</source>
        <translation>A cor em que os voxels mantidos são desenhados</translation>
    </message>
    <message>
        <source>Keep colour, opacity</source>
        <translation>Cor e opacidade do que se mantém</translation>
    </message>
    <message>
        <source>Train after each stroke</source>
        <translation>Treinar após cada traço</translation>
    </message>
    <message>
        <source>Use the occlusion field</source>
        <translation>Usar o campo de oclusão</translation>
    </message>
    <message>
        <source>Adds the occlusion spectrum&apos;s field (computed once, radius 4) to the features</source>
        <translation>Acrescenta aos atributos o campo do espectro de oclusão (calculado uma vez, raio 4)</translation>
    </message>
    <message>
        <source>Train</source>
        <translation>Treinar</translation>
    </message>
    <message>
        <source>Make TF</source>
        <translation>Criar FT</translation>
    </message>
    <message>
        <source>Clear strokes</source>
        <translation>Limpar traços</translation>
    </message>
    <message>
        <source>Paint keep stroke</source>
        <translation>Pintar traço de manter</translation>
    </message>
    <message>
        <source>Paint hide stroke</source>
        <translation>Pintar traço de ocultar</translation>
    </message>
    <message>
        <source>Erase strokes</source>
        <translation>Apagar traços</translation>
    </message>
    <message>
        <source>%1 keep, %2 hide voxels</source>
        <translation>%1 voxels a manter, %2 a ocultar</translation>
    </message>
    <message>
        <source>Keep colour</source>
        <translation>Cor do que se mantém</translation>
    </message>
    <message>
        <source>Training on %1 keep and %2 hide voxels...</source>
        <translation>Treinando com %1 voxels a manter e %2 a ocultar...</translation>
    </message>
    <message>
        <source>Train the paint classifier</source>
        <translation>Treinar o classificador de pintura</translation>
    </message>
    <message>
        <source>Training cancelled.</source>
        <translation>Treinamento cancelado.</translation>
    </message>
    <message>
        <source>Trained on %1 keep and %2 hide voxels in %3 s: %4 % of them right.</source>
        <translation>Treinado com %1 voxels a manter e %2 a ocultar em %3 s: %4 % deles certos.</translation>
    </message>
    <message>
        <source>Train again first: the classification is no longer in memory.</source>
        <translation>Treine de novo primeiro: a classificação não está mais na memória.</translation>
    </message>
    <message>
        <source>Make TF from the classification</source>
        <translation>Criar FT a partir da classificação</translation>
    </message>
    <message>
        <source>The nearest TF is a 2D TF (value x gradient): IoU %1 with the classification; a 1D TF reaches %2.</source>
        <translation>A FT mais próxima é uma FT 2D (valor x gradiente): IoU %1 com a classificação; uma FT 1D chega a %2.</translation>
    </message>
    <message>
        <source>The nearest TF is a 1D TF: IoU %1 with the classification (2D: %2).</source>
        <translation>A FT mais próxima é uma FT 1D: IoU %1 com a classificação (2D: %2).</translation>
    </message>
    <message>
        <source>Fit the nearest 1D or 2D TF to the classification, to edit and share</source>
        <translation>Ajustar à classificação a FT 1D ou 2D mais próxima, para editar e compartilhar</translation>
    </message>
    <message>
        <source>Save as label</source>
        <translation>Salvar como rótulo</translation>
    </message>
    <message>
        <source>Add the classification (its voxels above 0.5) to the label map as a new label, named and coloured as the kept voxels (Labels panel)</source>
        <translation>Acrescentar a classificação (seus voxels acima de 0,5) ao mapa de rótulos como um novo rótulo, com o nome e a cor dos voxels mantidos (painel Rótulos)</translation>
    </message>
    <message>
        <source>The label map has no free label value left.</source>
        <translation>O mapa de rótulos não tem mais valor de rótulo livre.</translation>
    </message>
    <message>
        <source>Painted %1</source>
        <translation>Pintado %1</translation>
    </message>
    <message>
        <source>painted classification</source>
        <translation>classificação pintada</translation>
    </message>
    <message>
        <source>Saved %1 voxels as label %2 of the label map (Labels panel).</source>
        <translation>%1 voxels salvos como rótulo %2 do mapa de rótulos (painel Rótulos).</translation>
    </message>
    <message>
        <source>Export DICOM SEG...</source>
        <translation>Exportar DICOM SEG...</translation>
    </message>
    <message>
        <source>Write the classification&apos;s probability as a fractional DICOM Segmentation, in the scan&apos;s frame of reference, for a PACS or another viewer</source>
        <translation>Grava a probabilidade da classificação como uma segmentação DICOM fracionária, no referencial do exame, para um PACS ou outro visualizador</translation>
    </message>
    <message>
        <source>Export the Classification as DICOM SEG</source>
        <translation>Exportar a classificação como DICOM SEG</translation>
    </message>
    <message>
        <source>DICOM Segmentation (*.dcm)</source>
        <translation>Segmentação DICOM (*.dcm)</translation>
    </message>
    <message>
        <source>Train first: there is no classification to export.</source>
        <translation>Treine primeiro: não há classificação para exportar.</translation>
    </message>
    <message>
        <source>Writing %1...</source>
        <translation>Gravando %1...</translation>
    </message>
    <message>
        <source>Export the classification as DICOM SEG</source>
        <translation>Exportar a classificação como DICOM SEG</translation>
    </message>
    <message>
        <source>keep</source>
        <translation>manter</translation>
    </message>
    <message>
        <source>%1 could not be written.</source>
        <translation>Não foi possível gravar %1.</translation>
    </message>
    <message>
        <source>Exported the classification to %1 (a fractional DICOM SEG).</source>
        <translation>Classificação exportada para %1 (um DICOM SEG fracionário).</translation>
    </message>
</context>
<context>
    <name>tfd::paint::PaintPlugin</name>
    <message>
        <source>Paint</source>
        <translation>Pintura</translation>
    </message>
</context>
<context>
    <name>tfd::som</name>
    <message>
        <source>A map needs 1 to 64 attributes, not %1.</source>
        <translation>Um mapa precisa de 1 a 64 atributos, não %1.</translation>
    </message>
    <message>
        <source>There are no training cases (is everything background?).</source>
        <translation>Não há casos de treinamento (tudo é fundo?).</translation>
    </message>
    <message>
        <source>The map&apos;s topology &quot;%1&quot; is not grid:WxH or sphere:F.</source>
        <translation>A topologia do mapa &quot;%1&quot; não é grid:LxA nem sphere:F.</translation>
    </message>
    <message>
        <source>The map holds %1 weights for %2 cells of dimension %3.</source>
        <translation>O mapa contém %1 pesos para %2 células de dimensão %3.</translation>
    </message>
    <message>
        <source>The map&apos;s weight %1 of cell %2 is not a number.</source>
        <translation>O peso %1 da célula %2 do mapa não é um número.</translation>
    </message>
    <message>
        <source>The signatures have %1 attributes but the map was trained on %2.</source>
        <translation>As assinaturas têm %1 atributos, mas o mapa foi treinado com %2.</translation>
    </message>
    <message>
        <source>Signatures of %1 attributes are too wide to reduce.</source>
        <translation>Assinaturas de %1 atributos são largas demais para reduzir.</translation>
    </message>
    <message>
        <source>This is not a TF Designer map (no &quot;format&quot;: &quot;tfdesigner-som&quot;).</source>
        <translation>Isto não é um mapa do TF Designer (sem &quot;format&quot;: &quot;tfdesigner-som&quot;).</translation>
    </message>
    <message>
        <source>The map has %1 normalisation ranges for %2 attributes.</source>
        <translation>O mapa tem %1 intervalos de normalização para %2 atributos.</translation>
    </message>
    <message>
        <source>The map&apos;s cells have %1 weights for %2 attributes.</source>
        <translation>As células do mapa têm %1 pesos para %2 atributos.</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>Não foi possível gravar %1: %2</translation>
    </message>
</context>
<context>
    <name>tfd::som::MapTransferFunction</name>
    <message>
        <source>A map TF&apos;s &quot;map&quot; must be grid or sphere, not &quot;%1&quot;.</source>
        <translation>O &quot;map&quot; de uma FT de mapa deve ser grid ou sphere, não &quot;%1&quot;.</translation>
    </message>
    <message>
        <source>A map TF&apos;s resolution %1 is outside 8 to 512.</source>
        <translation>A resolução %1 de uma FT de mapa está fora de 8 a 512.</translation>
    </message>
    <message>
        <source>A map TF holds %1 bytes of texels where %2 are needed.</source>
        <translation>Uma FT de mapa contém %1 bytes de texels onde são necessários %2.</translation>
    </message>
    <message>
        <source>the voxels&apos; map coordinates (%1) are not computed for this volume: train the map, or open the session that holds them.</source>
        <translation>as coordenadas no mapa dos voxels (%1) não foram calculadas para este volume: treine o mapa ou abra a sessão que as contém.</translation>
    </message>
</context>
<context>
    <name>tfd::som::MapView</name>
    <message>
        <source>Move the circle over the map; wheel or +/- changes its width, Up/Down its opacity, Space commits it. Right-drag turns a spherical map.</source>
        <translation>Mova o círculo sobre o mapa; a roda ou +/- mudam sua largura, Cima/Baixo sua opacidade, Espaço o confirma. Arrastar com o botão direito gira um mapa esférico.</translation>
    </message>
    <message>
        <source>Train a map to lay the voxels&apos; signatures out here.</source>
        <translation>Treine um mapa para dispor aqui as assinaturas dos voxels.</translation>
    </message>
    <message>
        <source>sigma %1  k %2</source>
        <translation>sigma %1  k %2</translation>
    </message>
</context>
<context>
    <name>tfd::som::SomPanel</name>
    <message>
        <source>Scalar value</source>
        <translation>Valor escalar</translation>
    </message>
    <message>
        <source>Gradient magnitude</source>
        <translation>Magnitude do gradiente</translation>
    </message>
    <message>
        <source>Second derivative</source>
        <translation>Segunda derivada</translation>
    </message>
    <message>
        <source>Local mean</source>
        <translation>Média local</translation>
    </message>
    <message>
        <source>Local standard deviation</source>
        <translation>Desvio padrão local</translation>
    </message>
    <message>
        <source>Local third moment (cube root)</source>
        <translation>Terceiro momento local (raiz cúbica)</translation>
    </message>
    <message>
        <source>Position x</source>
        <translation>Posição x</translation>
    </message>
    <message>
        <source>Position y</source>
        <translation>Posição y</translation>
    </message>
    <message>
        <source>Position z</source>
        <translation>Posição z</translation>
    </message>
    <message>
        <source>Field %1: %2</source>
        <translation>Campo %1: %2</translation>
    </message>
    <message>
        <source>Not trained.</source>
        <translation>Não treinado.</translation>
    </message>
    <message>
        <source>Map and training</source>
        <translation>Mapa e treinamento</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Grade</translation>
    </message>
    <message>
        <source>Sphere</source>
        <translation>Esfera</translation>
    </message>
    <message>
        <source>Grid: cells per side. Sphere: subdivisions per icosahedron edge (10 f^2 + 2 nodes).</source>
        <translation>Grade: células por lado. Esfera: subdivisões por aresta do icosaedro (10 f^2 + 2 nós).</translation>
    </message>
    <message>
        <source>Map</source>
        <translation>Mapa</translation>
    </message>
    <message>
        <source>Attribute</source>
        <translation>Atributo</translation>
    </message>
    <message>
        <source>Weight</source>
        <translation>Peso</translation>
    </message>
    <message>
        <source>Signature</source>
        <translation>Assinatura</translation>
    </message>
    <message>
        <source>Half-width of the neighbourhood of the local statistics, in voxels</source>
        <translation>Meia largura da vizinhança das estatísticas locais, em voxels</translation>
    </message>
    <message>
        <source>Neighbourhood radius</source>
        <translation>Raio da vizinhança</translation>
    </message>
    <message>
        <source>Stage 1 steps</source>
        <translation>Passos da etapa 1</translation>
    </message>
    <message>
        <source>Stage 2 steps</source>
        <translation>Passos da etapa 2</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Semente</translation>
    </message>
    <message>
        <source>Remove background below</source>
        <translation>Remover fundo abaixo de</translation>
    </message>
    <message>
        <source>Region growing from the volume&apos;s outer faces through voxels under the threshold; those voxels are not trained on and stay transparent</source>
        <translation>Crescimento de região a partir das faces externas do volume pelos voxels abaixo do limiar; esses voxels não entram no treinamento e ficam transparentes</translation>
    </message>
    <message>
        <source>Train Map</source>
        <translation>Treinar Mapa</translation>
    </message>
    <message>
        <source>Design on the map</source>
        <translation>Projetar no mapa</translation>
    </message>
    <message>
        <source>Signature as RGB</source>
        <translation>Assinatura como RGB</translation>
    </message>
    <message>
        <source>Transfer function</source>
        <translation>Função de transferência</translation>
    </message>
    <message>
        <source>Voxel histogram</source>
        <translation>Histograma de voxels</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>Mostrar</translation>
    </message>
    <message>
        <source>The signature element shown (and used as colour) in the %1 channel</source>
        <translation>O elemento da assinatura mostrado (e usado como cor) no canal %1</translation>
    </message>
    <message>
        <source>red</source>
        <translation>vermelho</translation>
    </message>
    <message>
        <source>green</source>
        <translation>verde</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>azul</translation>
    </message>
    <message>
        <source>Constant colour</source>
        <translation>Cor constante</translation>
    </message>
    <message>
        <source>Map coordinates as RGB</source>
        <translation>Coordenadas do mapa como RGB</translation>
    </message>
    <message>
        <source>Signature elements as RGB</source>
        <translation>Elementos da assinatura como RGB</translation>
    </message>
    <message>
        <source>Colour map over the red element</source>
        <translation>Mapa de cores sobre o elemento vermelho</translation>
    </message>
    <message>
        <source>The colour map, over the value of the signature element shown in red</source>
        <translation>O mapa de cores, sobre o valor do elemento da assinatura mostrado em vermelho</translation>
    </message>
    <message>
        <source>The constant colour</source>
        <translation>A cor constante</translation>
    </message>
    <message>
        <source>Gaussian Colour</source>
        <translation>Cor da Gaussiana</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Cor</translation>
    </message>
    <message>
        <source>Colour the clipping plane by map position</source>
        <translation>Colorir o plano de corte pela posição no mapa</translation>
    </message>
    <message>
        <source>The clipping plane&apos;s slice shows each voxel&apos;s map coordinates as colour; hover it to see the voxel on the map, click it to move the Gaussian there</source>
        <translation>A fatia do plano de corte mostra as coordenadas de mapa de cada voxel como cor; passe o mouse para ver o voxel no mapa, clique para mover a Gaussiana até lá</translation>
    </message>
    <message>
        <source>Opacity of the map colours over the slice&apos;s grey levels</source>
        <translation>Opacidade das cores do mapa sobre os tons de cinza da fatia</translation>
    </message>
    <message>
        <source>Commit Gaussian (Space)</source>
        <translation>Confirmar Gaussiana (Espaço)</translation>
    </message>
    <message>
        <source>Clear Map TF</source>
        <translation>Limpar FT do Mapa</translation>
    </message>
    <message>
        <source>Clear map TF</source>
        <translation>Limpar FT do mapa</translation>
    </message>
    <message>
        <source>Choose at least one attribute.</source>
        <translation>Escolha pelo menos um atributo.</translation>
    </message>
    <message>
        <source>Training %1 (%2 cells)...</source>
        <translation>Treinando %1 (%2 células)...</translation>
    </message>
    <message>
        <source>Training the map</source>
        <translation>Treinando o mapa</translation>
    </message>
    <message>
        <source>Training cancelled.</source>
        <translation>Treinamento cancelado.</translation>
    </message>
    <message>
        <source>Training failed: %1</source>
        <translation>O treinamento falhou: %1</translation>
    </message>
    <message>
        <source>%1: QE %2 after stage 1, %3 after stage 2; TE %4, %5; %6 s + %7 s.</source>
        <translation>%1: EQ %2 após a etapa 1, %3 após a etapa 2; ET %4, %5; %6 s + %7 s.</translation>
    </message>
    <message>
        <source>Start a map TF</source>
        <translation>Iniciar uma FT de mapa</translation>
    </message>
    <message>
        <source>none</source>
        <translation>nenhum</translation>
    </message>
    <message>
        <source>Add Gaussian on the map (k %1, sigma %2)</source>
        <translation>Adicionar Gaussiana no mapa (k %1, sigma %2)</translation>
    </message>
    <message>
        <source>The session&apos;s map could not be read: %1</source>
        <translation>O mapa da sessão não pôde ser lido: %1</translation>
    </message>
    <message>
        <source>Restoring the session&apos;s map (no retraining)...</source>
        <translation>Restaurando o mapa da sessão (sem retreinar)...</translation>
    </message>
    <message>
        <source>Restoring the map</source>
        <translation>Restaurando o mapa</translation>
    </message>
    <message>
        <source>Restoring the map failed: %1</source>
        <translation>A restauração do mapa falhou: %1</translation>
    </message>
    <message>
        <source>Map and voxel coordinates from the session: nothing recomputed.</source>
        <translation>Mapa e coordenadas dos voxels vindos da sessão: nada foi recalculado.</translation>
    </message>
    <message>
        <source>Occlusion (the occlusion spectrum)</source>
        <translation>Oclusão (o espectro de oclusão)</translation>
    </message>
</context>
<context>
    <name>tfd::som::SomPlugin</name>
    <message>
        <source>SOM Map</source>
        <translation>Mapa SOM</translation>
    </message>
</context>
<context>
    <name>tfd::tf2d</name>
    <message>
        <source>it holds no 2D transfer function boxes.</source>
        <translation>não contém caixas de função de transferência 2D.</translation>
    </message>
    <message>
        <source>its Boxes hold %1 numbers, not a multiple of 8 (x, y, width, height, r, g, b, alpha).</source>
        <translation>suas Boxes contêm %1 números, não um múltiplo de 8 (x, y, largura, altura, r, g, b, alfa).</translation>
    </message>
    <message>
        <source>box %1 is not a box (a size that is not positive, or a number that is not finite).</source>
        <translation>a caixa %1 não é uma caixa (um tamanho não positivo ou um número não finito).</translation>
    </message>
    <message>
        <source>not a ParaView state file (XML error at line %1: %2).</source>
        <translation>não é um arquivo de estado do ParaView (erro de XML na linha %1: %2).</translation>
    </message>
    <message>
        <source>ParaView&apos;s 2D TF is over value x gradient magnitude or value x a second array; this one is over %1 x %2.</source>
        <translation>A TF 2D do ParaView é sobre valor x magnitude do gradiente ou valor x um segundo array; esta é sobre %1 x %2.</translation>
    </message>
    <message>
        <source>ParaView&apos;s 2D TF holds boxes only; this one has a separable part (save it for 3D Slicer, .vp).</source>
        <translation>A TF 2D do ParaView contém apenas caixas; esta tem uma parte separável (salve-a para o 3D Slicer, .vp).</translation>
    </message>
    <message>
        <source>it has no widgets, and ParaView&apos;s 2D TF is its boxes.</source>
        <translation>não tem widgets, e a TF 2D do ParaView são suas caixas.</translation>
    </message>
    <message>
        <source>ParaView&apos;s 2D TF holds flat boxes; widget %1 is a %2.</source>
        <translation>A TF 2D do ParaView contém caixas planas; o widget %1 é um %2.</translation>
    </message>
    <message>
        <source>triangle</source>
        <translation>triângulo</translation>
    </message>
    <message>
        <source>Gaussian</source>
        <translation>gaussiana</translation>
    </message>
    <message>
        <source>rectangle with a falloff</source>
        <translation>retângulo com atenuação</translation>
    </message>
    <message>
        <source>ParaView 2D transfer function (*.pvsm *.py)</source>
        <translation>Função de transferência 2D do ParaView (*.pvsm *.py)</translation>
    </message>
    <message>
        <source>3D Slicer volume property (*.vp)</source>
        <translation>Propriedade de volume do 3D Slicer (*.vp)</translation>
    </message>
    <message>
        <source>3D Slicer volume property JSON (*.vp.json)</source>
        <translation>Propriedade de volume do 3D Slicer em JSON (*.vp.json)</translation>
    </message>
    <message>
        <source>3D Slicer holds a 1D TF with a gradient opacity; only a separable 2D TF over value x gradient magnitude without widgets is that (save it as TF Designer .json).</source>
        <translation>O 3D Slicer guarda uma FT 1D com opacidade do gradiente; só uma FT 2D separável sobre valor x magnitude do gradiente, sem widgets, é isso (salve-a como .json do TF Designer).</translation>
    </message>
    <message>
        <source>Select a widget to make visible (this 2D TF has %1).</source>
        <translation>Selecione um widget para tornar visível (esta FT 2D tem %1).</translation>
    </message>
    <message>
        <source>The 2D TF&apos;s attributes have no range over this volume.</source>
        <translation>Os atributos da FT 2D não têm intervalo neste volume.</translation>
    </message>
    <message>
        <source>Nothing is visible with this TF from this view.</source>
        <translation>Nada é visível com esta FT a partir desta vista.</translation>
    </message>
</context>
<context>
    <name>tfd::tf2d::Histogram2DView</name>
    <message>
        <source>Double-click: add a widget · drag: move · drag a handle: resize · Shift+drag a Gaussian: turn it · Delete: remove · wheel: zoom · middle or Alt+drag: pan</source>
        <translation>Clique duplo: adicionar um widget · arrastar: mover · arrastar uma alça: redimensionar · Shift+arrastar uma gaussiana: girá-la · Delete: remover · roda: zoom · botão do meio ou Alt+arrastar: deslocar</translation>
    </message>
    <message>
        <source>The active transfer function is not a 2D TF: New 2D TF starts one.</source>
        <translation>A função de transferência ativa não é uma TF 2D: Nova TF 2D inicia uma.</translation>
    </message>
    <message>
        <source>data units</source>
        <translation>unidades dos dados</translation>
    </message>
    <message>
        <source>per mm</source>
        <translation>por mm</translation>
    </message>
    <message>
        <source>per mm²</source>
        <translation>por mm²</translation>
    </message>
    <message>
        <source>Add %1</source>
        <translation>Adicionar %1</translation>
    </message>
    <message>
        <source>rectangle</source>
        <translation>retângulo</translation>
    </message>
    <message>
        <source>triangle</source>
        <translation>triângulo</translation>
    </message>
    <message>
        <source>Gaussian</source>
        <translation>Gaussiana</translation>
    </message>
    <message>
        <source>Remove widget</source>
        <translation>Remover widget</translation>
    </message>
    <message>
        <source>Move widget</source>
        <translation>Mover widget</translation>
    </message>
    <message>
        <source>Turn Gaussian</source>
        <translation>Girar gaussiana</translation>
    </message>
    <message>
        <source>Resize widget</source>
        <translation>Redimensionar widget</translation>
    </message>
    <message numerus="yes">
        <source>%1 %2, %3 %4: %n voxel(s)</source>
        <translation>
            <numerusform>%1 %2, %3 %4: %n voxel</numerusform>
            <numerusform>%1 %2, %3 %4: %n voxels</numerusform>
        </translation>
    </message>
    <message>
        <source>orange: visibility in the view</source>
        <translation>laranja: visibilidade na vista</translation>
    </message>
</context>
<context>
    <name>tfd::tf2d::Tf2dPanel</name>
    <message>
        <source>Value × gradient magnitude</source>
        <translation>Valor × magnitude do gradiente</translation>
    </message>
    <message>
        <source>Value × second derivative</source>
        <translation>Valor × segunda derivada</translation>
    </message>
    <message>
        <source>Field × field</source>
        <translation>Campo × campo</translation>
    </message>
    <message>
        <source>Triangle</source>
        <translation>Triângulo</translation>
    </message>
    <message>
        <source>Rectangle</source>
        <translation>Retângulo</translation>
    </message>
    <message>
        <source>Gaussian</source>
        <translation>Gaussiana</translation>
    </message>
    <message>
        <source>The shape a double-click on the histogram adds</source>
        <translation>A forma que um clique duplo no histograma adiciona</translation>
    </message>
    <message>
        <source>New 2D TF</source>
        <translation>Nova TF 2D</translation>
    </message>
    <message>
        <source>Make the active transfer function an empty 2D TF over these attributes</source>
        <translation>Torna a função de transferência ativa uma TF 2D vazia sobre estes atributos</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Excluir</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Ajustar</translation>
    </message>
    <message>
        <source>Attributes</source>
        <translation>Atributos</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Adicionar</translation>
    </message>
    <message>
        <source>The part of the widget&apos;s half size over which its opacity ramps up from the edge</source>
        <translation>A parte da meia largura do widget ao longo da qual sua opacidade sobe a partir da borda</translation>
    </message>
    <message>
        <source>The widget&apos;s colour</source>
        <translation>A cor do widget</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Opacidade</translation>
    </message>
    <message>
        <source>Falloff</source>
        <translation>Atenuação</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Cor</translation>
    </message>
    <message>
        <source>Widget Colour</source>
        <translation>Cor do Widget</translation>
    </message>
    <message>
        <source>Widget colour</source>
        <translation>Cor do widget</translation>
    </message>
    <message>
        <source>field %1</source>
        <translation>campo %1</translation>
    </message>
    <message>
        <source>2D TF attributes</source>
        <translation>Atributos da TF 2D</translation>
    </message>
    <message>
        <source>Computing the joint histogram...</source>
        <translation>Calculando o histograma conjunto...</translation>
    </message>
    <message>
        <source>2D histogram</source>
        <translation>Histograma 2D</translation>
    </message>
    <message>
        <source>%1 x %2 over %3 voxels: double-click to add a widget.</source>
        <translation>%1 x %2 sobre %3 voxels: clique duas vezes para adicionar um widget.</translation>
    </message>
    <message>
        <source>%1 from</source>
        <translation>%1 de</translation>
    </message>
    <message>
        <source>%1 to</source>
        <translation>%1 até</translation>
    </message>
    <message>
        <source>apex %1</source>
        <translation>ápice %1</translation>
    </message>
    <message>
        <source>half width</source>
        <translation>meia largura</translation>
    </message>
    <message>
        <source>centre %1</source>
        <translation>centro %1</translation>
    </message>
    <message>
        <source>sigma %1</source>
        <translation>sigma %1</translation>
    </message>
    <message>
        <source>angle</source>
        <translation>ângulo</translation>
    </message>
    <message>
        <source>Edit widget</source>
        <translation>Editar widget</translation>
    </message>
    <message>
        <source>Value × occlusion</source>
        <translation>Valor × oclusão</translation>
    </message>
    <message>
        <source>The occlusion spectrum: each voxel&apos;s mean occupancy around it (computed in the background; the Visibility designer sets its radius)</source>
        <translation>O espectro de oclusão: a ocupação média em torno de cada voxel (calculada em segundo plano; o editor de Visibilidade define o raio)</translation>
    </message>
    <message>
        <source>Make visible</source>
        <translation>Tornar visível</translation>
    </message>
    <message>
        <source>Lower the opacity of the widgets that hide the selected one (and raise its own if needed), keeping every widget&apos;s place and shape</source>
        <translation>Reduz a opacidade dos widgets que escondem o selecionado (e aumenta a dele se preciso), mantendo o lugar e a forma de cada widget</translation>
    </message>
    <message>
        <source>The attributes&apos; data is not computed yet; try again when the view has drawn this TF.</source>
        <translation>Os dados dos atributos ainda não foram calculados; tente de novo quando a vista tiver desenhado esta FT.</translation>
    </message>
    <message>
        <source>Searching for the opacities that show widget %1...</source>
        <translation>Procurando as opacidades que mostram o widget %1...</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <source>Make widget %1 visible</source>
        <translation>Tornar o widget %1 visível</translation>
    </message>
    <message>
        <source>Share of widget %1: %2 % before, %3 % after (%4 views measured).</source>
        <translation>Parcela do widget %1: %2 % antes, %3 % depois (%4 vistas medidas).</translation>
    </message>
    <message>
        <source>The TF changed during the search; nothing was applied.</source>
        <translation>A FT mudou durante a busca; nada foi aplicado.</translation>
    </message>
</context>
<context>
    <name>tfd::tf2d::Tf2dPlugin</name>
    <message>
        <source>2D Transfer Function</source>
        <translation>Função de Transferência 2D</translation>
    </message>
</context>
<context>
    <name>tfd::tf2d::TransferFunction2D</name>
    <message>
        <source>it reads field %1, which the volume does not have.</source>
        <translation>lê o campo %1, que o volume não tem.</translation>
    </message>
    <message>
        <source>the %1 of field %2 (kernel %3 voxels) is not computed yet.</source>
        <translation>a %1 do campo %2 (núcleo de %3 voxels) ainda não foi calculada.</translation>
    </message>
    <message>
        <source>gradient magnitude</source>
        <translation>magnitude do gradiente</translation>
    </message>
    <message>
        <source>second derivative</source>
        <translation>segunda derivada</translation>
    </message>
    <message>
        <source>A 2D TF&apos;s &quot;attributes&quot; are two of value, gradient-magnitude, second-derivative, field:K.</source>
        <translation>Os &quot;attributes&quot; de uma TF 2D são dois entre value, gradient-magnitude, second-derivative, field:K.</translation>
    </message>
    <message>
        <source>A 2D TF&apos;s &quot;aspect&quot; must be a positive number.</source>
        <translation>O &quot;aspect&quot; de uma TF 2D deve ser um número positivo.</translation>
    </message>
    <message>
        <source>Widget %1 is not a JSON object.</source>
        <translation>O widget %1 não é um objeto JSON.</translation>
    </message>
    <message>
        <source>Widget %1 has the unknown shape &quot;%2&quot; (rectangle, triangle or gaussian).</source>
        <translation>O widget %1 tem a forma desconhecida &quot;%2&quot; (rectangle, triangle ou gaussian).</translation>
    </message>
    <message>
        <source>Widget %1 needs &quot;color&quot;: [r, g, b] from 0 to 1.</source>
        <translation>O widget %1 precisa de &quot;color&quot;: [r, g, b] de 0 a 1.</translation>
    </message>
    <message>
        <source>Widget %1 needs an &quot;opacity&quot; from 0 to 1.</source>
        <translation>O widget %1 precisa de uma &quot;opacity&quot; de 0 a 1.</translation>
    </message>
    <message>
        <source>Widget %1 (%2) has missing or invalid extents.</source>
        <translation>O widget %1 (%2) tem extensões ausentes ou inválidas.</translation>
    </message>
    <message>
        <source>The separable part: %1</source>
        <translation>A parte separável: %1</translation>
    </message>
    <message>
        <source>The separable part&apos;s &quot;secondOpacity&quot; holds pairs [value, opacity].</source>
        <translation>O &quot;secondOpacity&quot; da parte separável contém pares [valor, opacidade].</translation>
    </message>
    <message>
        <source>the occlusion of field %1 is not computed yet.</source>
        <translation>a oclusão do campo %1 ainda não foi calculada.</translation>
    </message>
    <message>
        <source>the occlusion of field %1 at radius %2 is not computed yet.</source>
        <translation>a oclusão do campo %1 no raio %2 ainda não foi calculada.</translation>
    </message>
</context>
<context>
    <name>tfd::visibility</name>
    <message>
        <source>Nothing is visible with this TF from this view.</source>
        <translation>Nada é visível com esta FT a partir desta vista.</translation>
    </message>
    <message>
        <source>Balance needs at least two ranges with opacity; this TF has %1.</source>
        <translation>Equilibrar precisa de pelo menos duas faixas com opacidade; esta FT tem %1.</translation>
    </message>
</context>
<context>
    <name>tfd::visibility::VisibilityPanel</name>
    <message>
        <source>Range with opacity</source>
        <translation>Faixa com opacidade</translation>
    </message>
    <message>
        <source>Share of what is seen</source>
        <translation>Parte do que se vê</translation>
    </message>
    <message>
        <source>Click a range to make it the target.</source>
        <translation>Clique numa faixa para torná-la o alvo.</translation>
    </message>
    <message>
        <source>Visibility-driven opacity</source>
        <translation>Opacidade guiada pela visibilidade</translation>
    </message>
    <message>
        <source>From the plot</source>
        <translation>Do gráfico</translation>
    </message>
    <message>
        <source>The interval selected on the 1D editor&apos;s plot</source>
        <translation>O intervalo selecionado no gráfico do editor 1D</translation>
    </message>
    <message>
        <source>Target range</source>
        <translation>Faixa alvo</translation>
    </message>
    <message>
        <source>Make visible</source>
        <translation>Tornar visível</translation>
    </message>
    <message>
        <source>Lower the opacity of what hides the target range (and raise the target&apos;s if needed), keeping the TF&apos;s shape</source>
        <translation>Baixar a opacidade do que esconde a faixa alvo (e subir a do alvo se preciso), mantendo a forma da FT</translation>
    </message>
    <message>
        <source>Balance</source>
        <translation>Equilibrar</translation>
    </message>
    <message>
        <source>Scale each range with opacity so each takes an equal share of what is seen</source>
        <translation>Escalar cada faixa com opacidade para que cada uma ocupe uma parte igual do que se vê</translation>
    </message>
    <message>
        <source>Occlusion spectrum</source>
        <translation>Espectro de oclusão</translation>
    </message>
    <message>
        <source> voxels</source>
        <translation> voxels</translation>
    </message>
    <message>
        <source>Radius</source>
        <translation>Raio</translation>
    </message>
    <message>
        <source>Compute occlusion</source>
        <translation>Calcular a oclusão</translation>
    </message>
    <message>
        <source>Each voxel&apos;s mean occupancy within the radius: offered as the 2D designer&apos;s second axis (value x occlusion) and as a SOM signature element</source>
        <translation>A ocupação média em torno de cada voxel dentro do raio: oferecida como segundo eixo do editor 2D (valor x oclusão) e como elemento da assinatura do SOM</translation>
    </message>
    <message>
        <source>Open a volume to see what its rendering is made of.</source>
        <translation>Abra um volume para ver do que sua renderização é feita.</translation>
    </message>
    <message>
        <source>The view&apos;s visibility is measured after each full frame.</source>
        <translation>A visibilidade da vista é medida após cada quadro completo.</translation>
    </message>
    <message>
        <source>The view (%1 x %2 rays) is %3 opaque. What it shows, by %4:</source>
        <translation>A vista (%1 x %2 raios) está %3 opaca. O que ela mostra, por %4:</translation>
    </message>
    <message>
        <source>Visibility-driven opacity edits 1D TFs; a %1 TF has none over this volume.</source>
        <translation>A opacidade guiada pela visibilidade edita FTs 1D; uma FT %1 não tem forma 1D sobre este volume.</translation>
    </message>
    <message>
        <source>Balancing...</source>
        <translation>Equilibrando...</translation>
    </message>
    <message>
        <source>Searching for the opacity that shows %1...</source>
        <translation>Procurando a opacidade que mostra %1...</translation>
    </message>
    <message>
        <source>Balance visibility</source>
        <translation>Equilibrar a visibilidade</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <source>Make %1 visible</source>
        <translation>Tornar %1 visível</translation>
    </message>
    <message>
        <source>Spread from even: %1 before, %2 after. Shares now %3.</source>
        <translation>Desvio do equilíbrio: %1 antes, %2 depois. Partes agora %3.</translation>
    </message>
    <message>
        <source>Share of %1: %2 before, %3 after.</source>
        <translation>Parte de %1: %2 antes, %3 depois.</translation>
    </message>
    <message>
        <source>Computing occlusion (radius %1)...</source>
        <translation>Calculando a oclusão (raio %1)...</translation>
    </message>
    <message>
        <source>Occlusion field</source>
        <translation>Campo de oclusão</translation>
    </message>
    <message>
        <source>Occlusion (radius %1) is ready: choose &quot;occlusion&quot; as the 2D designer&apos;s second attribute, or a SOM signature element. It is saved with the session.</source>
        <translation>A oclusão (raio %1) está pronta: escolha &quot;oclusão&quot; como segundo atributo do editor 2D, ou como elemento da assinatura do SOM. Ela é salva com a sessão.</translation>
    </message>
</context>
<context>
    <name>tfd::visibility::VisibilityPlugin</name>
    <message>
        <source>Visibility</source>
        <translation>Visibilidade</translation>
    </message>
</context>
</TS>
