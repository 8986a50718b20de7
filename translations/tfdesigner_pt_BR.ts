<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="pt_BR">
<context>
    <name>main</name>
    <message>
        <source>Design transfer functions for direct volume rendering.</source>
        <translation>Projete funções de transferência para visualização volumétrica direta.</translation>
    </message>
    <message>
        <source>Volume, folder or session (.tfds) to open; the sample when omitted.</source>
        <translation>Volume, pasta ou sessão (.tfds) a abrir; a amostra quando omitido.</translation>
    </message>
    <message>
        <source>Save a picture of the window to &lt;file&gt; once the volume is shown, then quit.</source>
        <translation>Salva uma imagem da janela em &lt;file&gt; quando o volume for exibido e encerra.</translation>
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
    <name>tfd::Document</name>
    <message>
        <source>Restore saved transfer function</source>
        <translation>Restaurar função de transferência salva</translation>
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
        <translation><numerusform>Renderizando %n miniatura</numerusform><numerusform>Renderizando %n miniaturas</numerusform></translation>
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
        <source>wrong interface id "%1" (expected "%2")</source>
        <translation>identificador de interface errado "%1" (esperado "%2")</translation>
    </message>
    <message>
        <source>metadata has a missing or malformed "id" ("%1")</source>
        <translation>metadados com "id" ausente ou malformado ("%1")</translation>
    </message>
    <message>
        <source>metadata has no "name"</source>
        <translation>metadados sem "name"</translation>
    </message>
    <message>
        <source>metadata has a missing or malformed "version" ("%1")</source>
        <translation>metadados com "version" ausente ou malformado ("%1")</translation>
    </message>
    <message>
        <source>metadata has a missing or malformed "compatVersion" ("%1")</source>
        <translation>metadados com "compatVersion" ausente ou malformado ("%1")</translation>
    </message>
    <message>
        <source>"compatVersion" %1 is newer than "version" %2</source>
        <translation>"compatVersion" %1 é mais recente que "version" %2</translation>
    </message>
    <message>
        <source>duplicate plugin id "%1" (already loaded from %2)</source>
        <translation>identificador de plugin duplicado "%1" (já carregado de %2)</translation>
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
</context>
<context>
    <name>tfd::TransferFunction</name>
    <message>
        <source>Unknown transfer function kind "%1".</source>
        <translation>Tipo de função de transferência desconhecido "%1".</translation>
    </message>
</context>
<context>
    <name>tfd::TransferFunction1D</name>
    <message>
        <source>Not a 1D transfer function (kind "%1").</source>
        <translation>Não é uma função de transferência 1D (tipo "%1").</translation>
    </message>
    <message>
        <source>The transfer function's "range" must be two numbers.</source>
        <translation>O "range" da função de transferência deve ter dois números.</translation>
    </message>
    <message>
        <source>The transfer function's range [%1, %2] is not valid.</source>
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
</context>
<context>
    <name>tfd::VolumeIO</name>
    <message>
        <source>The sample size "%1" must be a whole number from 8 to 1024.</source>
        <translation>O tamanho da amostra "%1" deve ser um número inteiro de 8 a 1024.</translation>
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
        <source>%1: no reader for this kind of file is available in this build.</source>
        <translation>%1: nenhum leitor para este tipo de arquivo está disponível nesta versão.</translation>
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
        <translation><numerusform>%1 (+%n outro)</numerusform><numerusform>%1 (+%n outros)</numerusform></translation>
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
        <translation><numerusform>%n plugin não pôde ser carregado: veja Plugins &gt; Sobre os plugins.</numerusform><numerusform>%n plugins não puderam ser carregados: veja Plugins &gt; Sobre os plugins.</numerusform></translation>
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
        <source>Open Volume</source>
        <translation>Abrir volume</translation>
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
        <source>&amp;Reset Camera</source>
        <translation>&amp;Redefinir câmera</translation>
    </message>
    <message>
        <source>&amp;Shading</source>
        <translation>&amp;Sombreamento</translation>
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
        <source>%1 x %2 x %3 %4</source>
        <translation>%1 x %2 x %3 %4</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Aberto: %1</translation>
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
        <source>Export Image</source>
        <translation>Exportar imagem</translation>
    </message>
    <message>
        <source>Size (width x height):</source>
        <translation>Tamanho (largura x altura):</translation>
    </message>
    <message>
        <source>"%1" is not a size from 1x1 to 16384x16384.</source>
        <translation>"%1" não é um tamanho de 1x1 a 16384x16384.</translation>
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
        <source>About TF Designer</source>
        <translation>Sobre o TF Designer</translation>
    </message>
    <message>
        <source>&lt;h3&gt;TF Designer %1&lt;/h3&gt;&lt;p&gt;Design transfer functions for direct volume rendering: a gallery generated by boundary emphasis and evolved by picking parents, a manual editor, a history tree, and self-organizing maps for multi-attribute data.&lt;/p&gt;&lt;p&gt;Renderer: %2&lt;/p&gt;</source>
        <translation>&lt;h3&gt;TF Designer %1&lt;/h3&gt;&lt;p&gt;Projete funções de transferência para visualização volumétrica direta: uma galeria gerada por ênfase de fronteiras e evoluída pela escolha de pais, um editor manual, uma árvore de histórico e mapas auto-organizáveis para dados multiatributo.&lt;/p&gt;&lt;p&gt;Renderizador: %2&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation>Alterações não salvas</translation>
    </message>
    <message>
        <source>The transfer function has changed since the session was last saved. Save the session first?</source>
        <translation>A função de transferência mudou desde que a sessão foi salva. Salvar a sessão primeiro?</translation>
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
    <name>tfd::app::VolumeView</name>
    <message>
        <source>Left drag: rotate · Middle or Shift+left drag: pan · Right drag or wheel: zoom · Ctrl+left drag: sweep the clipping plane</source>
        <translation>Arrastar com o botão esquerdo: girar · Botão do meio ou Shift+esquerdo: deslocar · Botão direito ou roda: zoom · Ctrl+esquerdo: deslocar o plano de corte</translation>
    </message>
    <message>
        <source>OpenGL 3.3 is not available; the view cannot draw</source>
        <translation>OpenGL 3.3 não está disponível; a vista não pode desenhar</translation>
    </message>
    <message>
        <source>Sweep clipping plane</source>
        <translation>Deslocar plano de corte</translation>
    </message>
</context>
<context>
    <name>tfd::plugins::HistoryPlugin</name>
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
    <name>tfd::plugins::HistoryTreeView</name>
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
    <name>tfd::plugins::ManualEditorPlugin</name>
    <message>
        <source>Reset</source>
        <translation>Redefinir</translation>
    </message>
    <message>
        <source>Replace the transfer function by the default ramp for this volume</source>
        <translation>Substitui a função de transferência pela rampa padrão deste volume</translation>
    </message>
    <message>
        <source>Reset transfer function</source>
        <translation>Redefinir função de transferência</translation>
    </message>
    <message>
        <source>Transfer Function</source>
        <translation>Função de transferência</translation>
    </message>
</context>
<context>
    <name>tfd::plugins::TransferFunctionPlot</name>
    <message>
        <source>Click to add a point, drag to move it, double-click to choose its colour, right-click or Delete to remove it</source>
        <translation>Clique para adicionar um ponto, arraste para movê-lo, clique duplo para escolher sua cor, botão direito ou Delete para removê-lo</translation>
    </message>
    <message>
        <source>The active transfer function is not one-dimensional.</source>
        <translation>A função de transferência ativa não é unidimensional.</translation>
    </message>
    <message>
        <source>Remove control point</source>
        <translation>Remover ponto de controle</translation>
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
        <source>value %1%2, opacity %3</source>
        <translation>valor %1%2, opacidade %3</translation>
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
        <source>Change control point colour</source>
        <translation>Mudar cor do ponto de controle</translation>
    </message>
</context>
</TS>