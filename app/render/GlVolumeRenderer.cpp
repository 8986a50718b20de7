#include "GlVolumeRenderer.h"

#include "tfd/CpuRenderer.h"
#include "tfd/LabelMap.h"

#include <QFile>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>

#include <algorithm>
#include <array>
#include <cmath>

namespace tfd::gl {

QString backendName(Backend backend) { return backend == Backend::Slicer ? QStringLiteral("slicer") : QStringLiteral("raycast"); }

QJsonObject settingsToJson(const RenderSettings& s) {
    static const char* const modes[3] = {"post", "simplified", "full"};
    return {{"backend", backendName(s.backend)},
            {"step", s.stepVoxels},
            {"classification", QLatin1String(modes[int(s.preIntegration)])},
            {"shading", s.shading},
            {"lighting", s.lighting.toJson()},
            {"skipping", s.emptySpaceSkipping},
            {"jitter", s.jitter},
            {"blend", blendModeName(s.blend)}};
}

RenderSettings settingsFromJson(const QJsonObject& j, const RenderSettings& fallback) {
    RenderSettings s = fallback;
    if (const auto b = backendFromName(j.value("backend").toString())) s.backend = *b;
    const double step = j.value("step").toDouble(double(s.stepVoxels));
    if (std::isfinite(step)) s.stepVoxels = std::clamp(float(step), 0.05f, 8.f);
    const QString mode = j.value("classification").toString();
    if (mode == QLatin1String("post")) s.preIntegration = PreIntegrationMode::Post;
    if (mode == QLatin1String("simplified")) s.preIntegration = PreIntegrationMode::Simplified;
    if (mode == QLatin1String("full")) s.preIntegration = PreIntegrationMode::Full;
    s.shading = j.value("shading").toBool(s.shading);
    if (j.value("lighting").isObject()) s.lighting = Lighting::fromJson(j.value("lighting").toObject());
    s.emptySpaceSkipping = j.value("skipping").toBool(s.emptySpaceSkipping);
    s.jitter = j.value("jitter").toBool(s.jitter);
    if (const auto blend = blendModeFromName(j.value("blend").toString())) s.blend = *blend;
    return s;
}

std::optional<Backend> backendFromName(const QString& name) {
    if (name == QLatin1String("raycast")) return Backend::RayCast;
    if (name == QLatin1String("slicer")) return Backend::Slicer;
    return std::nullopt;
}

RenderOptions referenceOptions(const RenderSettings& s, QSize size) {
    RenderOptions o;
    o.size = size;
    o.stepVoxels = s.stepVoxels;
    o.shading = s.shading;
    o.lighting = s.lighting;
    o.preIntegrated = s.preIntegration != PreIntegrationMode::Post;
    o.fullPreIntegration = s.preIntegration == PreIntegrationMode::Full;
    o.background = s.background;
    o.blend = s.blend;
    return o;
}

RenderSettings thumbnailSettings(const RenderSettings& view, const Volume& volume, QSize size, bool shading) {
    RenderSettings s = view;
    s.backend = Backend::RayCast;
    s.blend = BlendMode::Composite;  // a gallery compares designs as they composite
    s.preIntegration = PreIntegrationMode::Simplified;
    s.stepVoxels = thumbnailStep(volume, size);
    s.shading = shading;
    s.resolutionScale = 1.f;
    // No occlusion or shadows: each thumbnail is another TF, so each would rebuild the grid (a
    // gallery of 12 on a head CT: 12 builds for a second's worth of pictures).
    s.lighting.illumination = IlluminationTerms{};
    return s;
}

namespace {

// Texel formats (the memory budget of issue 24). The value texture is the data's own format where
// GL has one (R8, R16, R16_SNORM: uploaded straight from the field, no copy) and normalised R16
// words otherwise, on every driver:
// - a hardware GPU filters 8- and 16-bit texels at full rate, and R32F would double the memory;
// - under llvmpipe R32F was faster than normalised R16 words (issue 17), but the field's own
//   texels are as fast or faster than R32F: ch2 (R8) 146 against 148 ms, the phantom (R16_SNORM)
//   71 against 78 ms, the 1 mm head CT 82 against 95 ms (docs/BENCHMARKS.md, "Memory"), at a
//   quarter or half of the memory, which there is the process's own.
// TFD_GL_TEXELS=float makes R32F texels again, for the benchmark that measures it.
// Precomputed normals (RGBA8, 4 bytes a voxel) save five fetches per shaded sample: shaded frames
// of the 1 mm head CT under llvmpipe took 179 ms with them against 285 ms with central differences
// in the shader (docs/BENCHMARKS.md, "Memory"). On a hardware GPU they live in device memory: up
// to 2^27 voxels (512 MiB). Under a software rasteriser they are process memory, twice a 16-bit
// field's size, and the host's budget is the tighter one (the app at 6x the data, issue 24): there
// they are kept up to 2^24 voxels (64 MiB: ch2, a 256^3 phantom) and to an eighth of the memory the
// system has free; a clinical scan shades with central differences (1.6x the shaded frame time on
// the 1 mm head CT under llvmpipe, 136 MiB less). They are uploaded slab by slab (kNormalSlab
// slices), never staged whole.
// TFD_GL_NORMALS=texture|shader overrides the choice, for the benchmark that measures it.
constexpr int kNormalSlab = 16;
constexpr std::size_t kHardwareNormalsLimit = std::size_t(1) << 27;
constexpr std::size_t kSoftwareNormalsLimit = std::size_t(1) << 24;

std::size_t texelBytes(GLenum internal) {
    switch (internal) {
        case GL_R8:
        case GL_R8_SNORM: return 1;
        case GL_R16:
        case GL_R16_SNORM: return 2;
        case GL_RGB16: return 6;
        case GL_RGBA16: return 8;
        case GL_RG8: return 2;
        case GL_RG16:
        case GL_R32F:
        case GL_RGBA8: return 4;
        default: return 4;
    }
}

QByteArray shaderSource(const QString& name) {
    QFile file(QStringLiteral(":/tfdesigner/shaders/") + name);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// A fragment shader: the version line, the variant's defines, the shared classification and
// shading, then its own body.
// The visibility variant writes a shader storage buffer: GLSL 4.30.
QByteArray fragmentSource(const QString& name, const QByteArray& defines, bool storage) {
    return QByteArray(storage ? "#version 430 core\n" : "#version 330 core\n") + defines + shaderSource(QStringLiteral("volume_common.glsl")) +
           shaderSource(name);
}

}  // namespace

GlVolumeRenderer::GlVolumeRenderer() = default;

QOpenGLShaderProgram* GlVolumeRenderer::program(Backend backend, int preIntegration, bool shading, bool skipping, bool normals, bool counting,
                                                int blend, bool illumination, bool visibility) {
    const int classification = std::max(m_classification, 0);
    if (visibility) {
        // Opacity only: shading changes colours, and visibility is measured for compositing.
        backend = Backend::RayCast;
        shading = counting = illumination = false;
        blend = 0;
    }
    if (classification != kTable1D || backend == Backend::Slicer) blend = 0;
    if (classification != kTable1D) preIntegration = 0;
    if (classification != kTable1D && classification != kTable2D && classification != kLabelMap) skipping = false;
    const bool slicer = backend == Backend::Slicer;
    if (slicer) skipping = counting = false;
    normals = normals && shading && classification != kVoxelColours;
    illumination = illumination && shading;
    const bool paired = classification == kTable2D && m_attrPaired;
    // A label map reads its value from the label texture (LABEL_VALUE_PACKED) or not at all (rows
    // that ignore it), so the ray needs no value per sample, unless the visibility histogram bins by it.
    const bool packed = classification == kLabelMap && m_labelValuePacked;
    const int key = (packed ? 1000000000 : 0) + (visibility ? 100000000 : 0) + (illumination ? 10000000 : 0) + blend * 1000000 +
                    (counting ? 100000 : 0) + (paired ? 10000 : 0) + (slicer ? 1000 : 0) + classification * 100 + preIntegration * 10 +
                    (normals ? 4 : 0) + (shading ? 2 : 0) + (skipping ? 1 : 0);
    auto& entry = m_programs[key];
    if (entry) return entry.get();
    const QByteArray defines = QByteArrayLiteral("#define CLASSIFICATION ") + QByteArray::number(classification) + "\n#define PREINTEGRATION " +
                               QByteArray::number(preIntegration) + "\n#define SHADING " + QByteArray(shading ? "1" : "0") + "\n#define SKIPPING " +
                               QByteArray(skipping ? "1" : "0") + "\n#define GRADIENT_TEXTURE " + QByteArray(normals ? "1" : "0") +
                               "\n#define CORRECTED_TABLE " +
                               QByteArray(slicer || (classification != kTable1D && classification != kLabelMap) ? "0" : "1") + "\n#define PAIRED " +
                               QByteArray(paired ? "1" : "0") + "\n#define COUNT_SAMPLES " + QByteArray(counting ? "1" : "0") +
                               "\n#define FRONT_KNOWN " + QByteArray(!slicer && classification == kTable1D && preIntegration == 2 ? "1" : "0") +
                               "\n#define BLEND " + QByteArray::number(blend) + "\n#define ILLUMINATION " + QByteArray(illumination ? "1" : "0") +
                               "\n#define VISIBILITY " + QByteArray(visibility ? "1" : "0") + "\n#define LABEL_VALUE_PACKED " +
                               QByteArray(classification == kLabelMap && m_labelValuePacked ? "1" : "0") + "\n";
    auto p = std::make_unique<QOpenGLShaderProgram>();
    const QString vertex = slicer ? QStringLiteral("slicer.vert") : QStringLiteral("raycast.vert");
    const QString fragment = slicer ? QStringLiteral("slicer.frag") : QStringLiteral("raycast.frag");
    if (!p->addShaderFromSourceCode(QOpenGLShader::Vertex, shaderSource(vertex)) ||
        !p->addShaderFromSourceCode(QOpenGLShader::Fragment, fragmentSource(fragment, defines, visibility)) || !p->link()) {
        m_shaderError = fragment + QStringLiteral(": ") + p->log();
        qWarning("%s", qPrintable(m_shaderError));
        m_programs.erase(key);
        return nullptr;
    }
    entry = std::move(p);
    return entry.get();
}
GlVolumeRenderer::~GlVolumeRenderer() = default;

bool GlVolumeRenderer::initialize(QString* error) {
    if (m_ready) return true;
    if (!initializeOpenGLFunctions()) {
        if (error) *error = QStringLiteral("OpenGL 3.3 core functions are not available");
        return false;
    }
    // The default variants of both back-ends, so a broken driver shows at once.
    if (!program(Backend::RayCast, 2, true, true, true) || !program(Backend::Slicer, 2, true, false, true)) {
        if (error) *error = m_shaderError;
        m_programs.clear();
        return false;
    }
    glGenVertexArrays(1, &m_emptyVao);
    glGenVertexArrays(1, &m_sliceVao);
    glGenBuffers(1, &m_sliceVbo);
    glBindVertexArray(m_sliceVao);
    glBindBuffer(GL_ARRAY_BUFFER, m_sliceVbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glBindVertexArray(0);
    maxTextureSize();  // reads the limit (and its test override) now
    const QByteArray renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    m_softwareRasteriser = renderer.contains("llvmpipe") || renderer.contains("softpipe") || renderer.contains("SWR");
    m_ready = true;
    return true;
}

void GlVolumeRenderer::release() {
    if (!m_ready) return;
    for (GLuint* t :
         {&m_volumeTex, &m_emptyDistanceTex, &m_blockRangeTex, &m_tfTex, &m_cumTex, &m_fullTex, &m_correctedTex, &m_coordTex, &m_mapTex, &m_mapCube,
          &m_rgbaTex, &m_normalTex, &m_attrTex, &m_table2Tex, &m_illumTex, &m_centroidTex, &m_labelTex, &m_labelNormalTex, &m_labelRowsTex}) {
        if (*t) glDeleteTextures(1, t);
        *t = 0;
    }
    if (m_accumFbo) glDeleteFramebuffers(1, &m_accumFbo);
    if (m_accumTex) glDeleteTextures(1, &m_accumTex);
    m_accumFbo = m_accumTex = 0;
    m_accumSize = QSize();
    m_illuminationGrids = {};
    m_illumGrid = nullptr;
    glDeleteVertexArrays(1, &m_emptyVao);
    glDeleteVertexArrays(1, &m_sliceVao);
    glDeleteBuffers(1, &m_sliceVbo);
    if (m_visibilityBuffer) glDeleteBuffers(1, &m_visibilityBuffer);
    m_visibilityBuffer = 0;
    m_visibilitySupported.reset();
    m_textureBytes.clear();
    m_programs.clear();
    m_ready = false;
    m_hasVolume = false;
    m_classification = -1;
    m_coordSource.reset();
    m_valueKeep.reset();
    m_valueSource = nullptr;
    m_attrSource = nullptr;
    m_attrKeep.reset();
    m_occupied.clear();
}

int GlVolumeRenderer::maxTextureSize() {
    if (!m_maxTextureSize) {
        glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &m_maxTextureSize);
        bool ok = false;
        const int forced = qEnvironmentVariableIntValue("TFD_GL_MAX_TEXTURE_SIZE", &ok);
        if (ok && forced >= 2) m_maxTextureSize = std::min(m_maxTextureSize, forced);
    }
    return m_maxTextureSize;
}

GLuint GlVolumeRenderer::texture3D(GLuint& name, GLenum internal, const Volume::Dimensions& dims, GLenum format, GLenum type, const void* data,
                                   GLint filter) {
    if (!name) glGenTextures(1, &name);
    m_textureBytes[name] = std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]) * texelBytes(internal);
    glBindTexture(GL_TEXTURE_3D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage3D(GL_TEXTURE_3D, 0, GLint(internal), dims[0], dims[1], dims[2], 0, format, type, data);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, filter);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
    return name;
}

void GlVolumeRenderer::clearVolume() {
    m_litClassification.reset();
    m_litVolume = nullptr;
    m_illuminationGrids = {};
    m_illumGrid = nullptr;
    m_attrBlocks.reset();
    m_hasVolume = false;
    m_valueSource = nullptr;
    m_valueKeep.reset();
    m_attrSource = nullptr;
    m_attrKeep.reset();
    m_coordSource.reset();
    m_labelSource.reset();
    m_normalsReady = false;
    m_words = nullptr;
    m_nativeSource = nullptr;
    m_downsampledSource = nullptr;
    m_ownedWords.clear();
    m_ownedWords.shrink_to_fit();
    m_blocks.reset();
    m_notice.clear();
}

void GlVolumeRenderer::uploadVolume(const Volume& volume) {
    clearVolume();
    if (!m_ready || volume.fieldCount() == 0) return;
    const VolumeFrame frame(volume);
    m_halfExtent = frame.halfExtent;
    m_minSpacing = frame.minSpacing;
    m_radius = frame.radius;
    m_fullDims = volume.dimensions();
    m_hasVolume = true;
    TableAxis primary;
    uploadValues(volume, primary);
}

std::uint64_t GlVolumeRenderer::voxelBudget() {
    // The side's cube, but at most 2^30 voxels (2 GiB at 16 bits); a 2048^3 texture, which
    // drivers may advertise, would not fit the GPUs this runs on.
    const int side = maxTextureSize();
    return std::min<std::uint64_t>({std::uint64_t(side) * std::uint64_t(side) * std::uint64_t(side), std::uint64_t(1) << 30, m_voxelLimit});
}

void GlVolumeRenderer::uploadValues(const Volume& volume, const TableAxis& axis) {
    const TextureVolume layout = TextureVolume::layout(volume, maxTextureSize(), voxelBudget());
    const ScalarField* field = axis.derived ? nullptr : &volume.field(axis.field);
    const bool floatTexels = useFloatTexels(layout.voxelCount());
    const NativeTexels native = field && !layout.downsampled() && !floatTexels ? NativeTexels::of(*field) : NativeTexels{};
    if (native.format != NativeTexels::Format::None) {
        if (field == m_nativeSource && m_volumeTex) return;
        // The field's own voxels, straight from its storage: no staging copy.
        const GLenum internal = native.format == NativeTexels::Format::UNorm8    ? GL_R8
                                : native.format == NativeTexels::Format::UNorm16 ? GL_R16
                                                                                 : GL_R16_SNORM;
        const GLenum type = native.format == NativeTexels::Format::UNorm8    ? GL_UNSIGNED_BYTE
                            : native.format == NativeTexels::Format::UNorm16 ? GL_UNSIGNED_SHORT
                                                                             : GL_SHORT;
        texture3D(m_volumeTex, internal, layout.dims, GL_RED, type, field->data(), GL_LINEAR);
        m_blocks = BlockRanges::compute(*field, layout.dims);
        m_ownedWords.clear();
        m_ownedWords.shrink_to_fit();
        m_words = nullptr;
        m_nativeSource = field;
        m_downsampledSource = nullptr;
        m_valueScale = native.scale;
        m_valueOffset = native.offset;
        m_dataRange = field->range();
        m_valueSource = nullptr;
        m_valueKeep.reset();
    } else if (field && layout.downsampled()) {
        // Too large for the GPU: box-filtered from the field's own values.
        if (field == m_downsampledSource && m_volumeTex) return;
        m_ownedWords = TextureVolume::make(volume, *field, maxTextureSize(), voxelBudget()).data;
        m_ownedWords.shrink_to_fit();
        m_words = m_ownedWords.data();
        uploadWords(layout, floatTexels);
        m_nativeSource = nullptr;
        m_downsampledSource = field;
        m_valueScale = 1.f;
        m_valueOffset = 0.f;
        m_dataRange = field->range();
        m_valueSource = nullptr;
        m_valueKeep.reset();
    } else {
        AxisTexture values = AxisTexture::of(volume, axis);
        if (values.owned.empty() && values.data == m_valueSource && !m_nativeSource && m_volumeTex) return;
        const bool converted = !values.owned.empty();
        m_ownedWords.clear();
        if (layout.downsampled())
            m_ownedWords = TextureVolume::make(volume, values.data, maxTextureSize(), voxelBudget()).data;
        else if (converted)
            m_ownedWords = std::move(values.owned);  // the buffer moves: values.data stays valid
        m_ownedWords.shrink_to_fit();
        m_words = m_ownedWords.empty() ? values.data : m_ownedWords.data();
        uploadWords(layout, floatTexels);
        m_nativeSource = nullptr;
        m_downsampledSource = nullptr;
        m_valueScale = 1.f;
        m_valueOffset = 0.f;
        m_dataRange = values.range;
        m_valueSource = converted ? nullptr : values.data;
        m_valueKeep = axis.derived;
    }
    m_notice = layout.notice;
    ++m_valueUploads;
    m_normalsReady = false;
    const auto& b = m_blocks->blocks();
    m_volumeDims = layout.dims;
    m_textureSpacing = layout.spacing;
    // Decided once per upload: the choice reads the environment and /proc/meminfo, not for
    // every shaded frame.
    m_normalTextureWanted = normalsWanted();
    std::vector<std::uint8_t> none(m_blocks->blockCount(), 0);  // every block occupied until the TF is known
    texture3D(m_emptyDistanceTex, GL_R8, {b[0], b[1], b[2]}, GL_RED, GL_UNSIGNED_BYTE, none.data(), GL_NEAREST);
    // The blocks' value ranges, for the projections' skipping (TF-independent: once per volume).
    std::vector<std::uint16_t> ranges(2 * m_blocks->blockCount());
    for (std::size_t i = 0; i < m_blocks->blockCount(); ++i) ranges[2 * i] = m_blocks->min(i), ranges[2 * i + 1] = m_blocks->max(i);
    texture3D(m_blockRangeTex, GL_RG16, {b[0], b[1], b[2]}, GL_RG, GL_UNSIGNED_SHORT, ranges.data(), GL_NEAREST);
    m_occupied.clear();
    m_occupancyDirty = true;
}

void GlVolumeRenderer::uploadWords(const TextureVolume& layout, bool floatTexels) {
    if (floatTexels) {
        // 32-bit float texels holding the same values as R16's normalisation (word / 65535).
        std::vector<float> normalised(layout.voxelCount());
        std::transform(m_words, m_words + normalised.size(), normalised.begin(), [](std::uint16_t w) { return float(w) / 65535.f; });
        texture3D(m_volumeTex, GL_R32F, layout.dims, GL_RED, GL_FLOAT, normalised.data(), GL_LINEAR);
    } else {
        texture3D(m_volumeTex, GL_R16, layout.dims, GL_RED, GL_UNSIGNED_SHORT, m_words, GL_LINEAR);
    }
    m_blocks = BlockRanges::compute(m_words, layout.dims);
}

void GlVolumeRenderer::copyValueWords(std::uint16_t* out, std::size_t stride) const {
    const std::size_t n = std::size_t(m_volumeDims[0]) * std::size_t(m_volumeDims[1]) * std::size_t(m_volumeDims[2]);
    if (m_words) {
        for (std::size_t i = 0; i < n; ++i) out[i * stride] = m_words[i];
        return;
    }
    if (!m_nativeSource) return;
    // The field's normalisation (ScalarField::normalised16()), computed here without its cache.
    const double span = m_dataRange.span(), lo = m_dataRange.min, scale = span > 0.0 ? 65535.0 / span : 0.0;
    visitTyped(*m_nativeSource, [&](const auto* data) {
        for (std::size_t i = 0; i < n; ++i)
            out[i * stride] = static_cast<std::uint16_t>(std::lround(std::clamp((double(data[i]) - lo) * scale, 0.0, 65535.0)));
    });
}

void GlVolumeRenderer::uploadAttribute(const Volume& volume, const TableAxis& axis) {
    AxisTexture values = AxisTexture::of(volume, axis);
    m_attrRange = values.range;
    if (values.owned.empty() && values.data == m_attrSource && m_attrTex && m_attrPairedWith == m_valueUploads) return;
    const TextureVolume texture = TextureVolume::make(volume, values.data, maxTextureSize(), voxelBudget());
    // Value and attribute interleaved in one RG16 texture where the value texture's words are
    // kept: a 2D table then costs one 3D fetch a sample, as a 1D table does (two separate
    // fetches made a 2D frame 40 to 60% dearer than a 1D one under llvmpipe).
    m_attrPaired = (m_words || m_nativeSource) && texture.dims == m_volumeDims;
    if (m_attrPaired) {
        std::vector<std::uint16_t> pairs(2 * texture.data.size());
        copyValueWords(pairs.data(), 2);
        for (std::size_t i = 0; i < texture.data.size(); ++i) pairs[2 * i + 1] = texture.data[i];
        texture3D(m_attrTex, GL_RG16, texture.dims, GL_RG, GL_UNSIGNED_SHORT, pairs.data(), GL_LINEAR);
    } else {
        texture3D(m_attrTex, GL_R16, texture.dims, GL_RED, GL_UNSIGNED_SHORT, texture.data.data(), GL_LINEAR);
    }
    m_attrBlocks = BlockRanges::compute(texture.data.data(), texture.dims);
    m_attrSource = values.owned.empty() ? values.data : nullptr;
    m_attrPairedWith = m_valueUploads;
    m_attrKeep = axis.derived;
}

void GlVolumeRenderer::uploadTable(GLuint& name, const std::vector<Rgba>& entries, int width, int height) {
    if (!name) glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, entries.data());
    for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glTexParameteri(GL_TEXTURE_2D, p, GL_LINEAR);
    for (GLenum p : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T}) glTexParameteri(GL_TEXTURE_2D, p, GL_CLAMP_TO_EDGE);
}

void GlVolumeRenderer::uploadClassification(const Volume& volume, const Classification& classification, bool preClassifyLookups) {
    uploadChecked(volume, classification, classification.validate(volume), preClassifyLookups);
}

void GlVolumeRenderer::uploadClassification(const Volume& volume, const ValidatedClassification& validated, bool preClassifyLookups) {
    uploadChecked(volume, validated.classification, validated.problem, preClassifyLookups);
}

void GlVolumeRenderer::uploadChecked(const Volume& volume, const Classification& classification, const QString& problem, bool preClassifyLookups) {
    m_classification = -1;
    m_drawError.clear();
    if (!m_ready) return;
    if (!m_hasVolume) {
        m_drawError = QStringLiteral("no volume is uploaded");
        return;
    }
    if (!problem.isEmpty()) {
        m_drawError = problem;
        return;
    }
    m_litClassification = classification;
    m_litVolume = &volume;
    ++m_classificationUploads;
    if (const auto* t = classification.as<Table1D>()) return uploadTable1D(volume, *t);
    if (const auto* t = classification.as<Table2D>()) return uploadTable2D(volume, *t);
    if (const auto* l = classification.as<CoordinateLookup>()) {
        if (preClassifyLookups) return uploadVoxelColours(volume, evaluatePerVoxel(*l));
        return uploadLookup(volume, *l);
    }
    if (const auto* v = classification.as<VoxelColours>()) return uploadVoxelColours(volume, *v);
    if (const auto* l = classification.as<LabelMap>()) return uploadLabelMap(volume, *l);
}

void GlVolumeRenderer::uploadTable1D(const Volume& volume, const Table1D& t) {
    uploadValues(volume, t.axis);
    m_table = t.table;
    m_mapping = TableMapping::of(t.axis.range, int(m_table.size()), m_dataRange);
    // The table and its integrals for simplified pre-integration (RGBA32F: the integrals exceed 1).
    uploadTable(m_tfTex, m_table, GLsizei(m_table.size()), 1);
    uploadTable(m_cumTex, preIntegrationTable(m_table), GLsizei(m_table.size()), 1);
    uploadTable(m_centroidTex, centroidTable(m_table), GLsizei(m_table.size()), 1);  // for visibility's slab centres
    m_classification = kTable1D;
    m_occupancyDirty = true;
    m_fullDirty = true;
    m_correctedLength = -1.f;
}

void GlVolumeRenderer::uploadTable2D(const Volume& volume, const Table2D& t) {
    uploadValues(volume, t.x);
    uploadAttribute(volume, t.y);
    uploadTable(m_table2Tex, t.table, t.width, t.height);
    const TableMapping mx = TableMapping::of(t.x.range, t.width, m_dataRange), my = TableMapping::of(t.y.range, t.height, m_attrRange);
    // In texture units, entry centres at (i + 0.5) / n. The value read from the value texture
    // (not paired) takes its texels' encoding; the paired texture holds normalised words.
    const float vs = m_attrPaired ? 1.f : m_valueScale, vo = m_attrPaired ? 0.f : m_valueOffset;
    m_table2Scale = QVector2D(vs * mx.scale / float(t.width), my.scale / float(t.height));
    m_table2Offset = QVector2D((vo * mx.scale + mx.offset + 0.5f) / float(t.width), (my.offset + 0.5f) / float(t.height));
    m_table2HalfTexel = QVector2D(0.5f / float(t.width), 0.5f / float(t.height));
    m_table2 = t.table;
    m_table2Size = QSize(t.width, t.height);
    m_table2Mapping[0] = mx;
    m_table2Mapping[1] = my;
    m_classification = kTable2D;
    m_occupancyDirty = true;
}

void GlVolumeRenderer::uploadLookup(const Volume& volume, const CoordinateLookup& l) {
    // Shading reads the primary field.
    uploadValues(volume, TableAxis{});
    if (m_volumeDims != volume.dimensions()) {
        m_drawError = QStringLiteral("the volume is too large for this GPU to look up its per-voxel coordinates at full resolution");
        return;
    }
    const auto& d = l.coordinates->dimensions();
    if (m_coordSource != l.coordinates || !m_coordTex) {
        texture3D(m_coordTex, GL_RGB16, d, GL_RGB, GL_UNSIGNED_SHORT, l.coordinates->words(), GL_LINEAR);
        m_coordSource = l.coordinates;
    }
    const int r = l.resolution;
    if (l.space == CoordinateLookup::Space::Plane) {
        uploadTable(m_mapTex, l.texels, r, r);
        m_classification = kPlaneLookup;
        return;
    }
    if (!m_mapCube) glGenTextures(1, &m_mapCube);
    glBindTexture(GL_TEXTURE_CUBE_MAP, m_mapCube);
    for (int face = 0; face < 6; ++face)
        glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), 0, GL_RGBA32F, r, r, 0, GL_RGBA, GL_FLOAT,
                     l.texels.data() + std::size_t(face) * std::size_t(r) * std::size_t(r));
    for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glTexParameteri(GL_TEXTURE_CUBE_MAP, p, GL_LINEAR);
    for (GLenum p : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) glTexParameteri(GL_TEXTURE_CUBE_MAP, p, GL_CLAMP_TO_EDGE);
    m_classification = kSphereLookup;
}

void GlVolumeRenderer::uploadVoxelColours(const Volume& volume, const VoxelColours& v) {
    uploadValues(volume, TableAxis{});
    if (m_volumeDims != volume.dimensions()) {
        m_drawError = QStringLiteral("the volume is too large for this GPU to hold its per-voxel colours at full resolution");
        return;
    }
    texture3D(m_rgbaTex, GL_RGBA8, volume.dimensions(), GL_RGBA, GL_UNSIGNED_BYTE, v.rgba->data(), GL_LINEAR);
    m_classification = kVoxelColours;
}

void GlVolumeRenderer::uploadLabelMap(const Volume& volume, const LabelMap& l) {
    uploadValues(volume, l.axis);
    if (m_volumeDims != volume.dimensions()) {
        m_drawError = QStringLiteral("the volume is too large for this GPU to hold its labels at full resolution");
        return;
    }
    // Rows that vary with the value (a TF inside a label) read it per sample: packed into the label
    // texture beside the membership, so one filtered fetch gives both (a separate value fetch made
    // such frames 1.5x to 1.7x of a 1D frame on ch2). Rows that do not read no value at all.
    bool flat = true;
    for (int r = 1; r < labels::kMaxRows && flat; ++r)
        for (int e = 1; e < l.entries && flat; ++e) flat = l.at(r, e) == l.at(r, 0);
    if (m_labelSource != l.surface || !m_labelTex || m_labelValuePacked == flat) {
        const labels::LabelSurface& surface = *l.surface;
        m_labelsMeet = surface.labelsMeet();
        m_labelValuePacked = !flat;
        const auto& d = volume.dimensions();
        const std::size_t slice = std::size_t(d[0]) * std::size_t(d[1]);
        const auto& rm = surface.rowAndMembership();
        if (m_labelValuePacked) {
            // RGBA16: the row and the other row (r, row * 256 + other, read unfiltered), the
            // membership (g), the lower row's share (b), the value over the field's range (a).
            const std::uint16_t* value = volume.field(l.axis.field).normalised16().data();
            texture3D(m_labelTex, GL_RGBA16, d, GL_RGBA, GL_UNSIGNED_SHORT, nullptr, GL_LINEAR);
            std::vector<std::array<std::uint16_t, 4>> texels(slice);
            for (int z = 0; z < d[2]; ++z) {
                for (std::size_t i = 0; i < slice; ++i) {
                    const std::size_t v = std::size_t(z) * slice + i;
                    const std::array<std::uint8_t, 2> meet = m_labelsMeet ? surface.meeting()[v] : std::array<std::uint8_t, 2>{0, 0};
                    texels[i] = {std::uint16_t(rm[v][0] * 256 + meet[0]), std::uint16_t(rm[v][1] * 257), std::uint16_t(meet[1] * 257), value[v]};
                }
                glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z, d[0], d[1], 1, GL_RGBA, GL_UNSIGNED_SHORT, texels.data());
            }
            const ValueRange fieldRange = volume.field(l.axis.field).range();
            m_labelValueScale = float(fieldRange.span() / m_dataRange.span());
            m_labelValueOffset = float((fieldRange.min - m_dataRange.min) / m_dataRange.span());
        } else if (!m_labelsMeet) {
            texture3D(m_labelTex, GL_RG8, d, GL_RG, GL_UNSIGNED_BYTE, rm.data(), GL_LINEAR);
        } else {
            // Where labels meet in the same texels (one fetch gives the row and the other row, one
            // filtered fetch the membership and the share), interleaved a slice at a time.
            texture3D(m_labelTex, GL_RGBA8, d, GL_RGBA, GL_UNSIGNED_BYTE, nullptr, GL_LINEAR);
            std::vector<std::array<std::uint8_t, 4>> texels(slice);
            for (int z = 0; z < d[2]; ++z) {
                for (std::size_t i = 0; i < slice; ++i) {
                    const std::size_t v = std::size_t(z) * slice + i;
                    const auto& meet = surface.meeting()[v];
                    texels[i] = {rm[v][0], rm[v][1], meet[0], meet[1]};
                }
                glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z, d[0], d[1], 1, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
            }
        }
        if (m_labelSource != l.surface || !m_labelNormalTex)
            texture3D(m_labelNormalTex, GL_RGBA8, d, GL_RGBA, GL_UNSIGNED_BYTE, surface.normals().data(), GL_LINEAR);
        m_labelSource = l.surface;
    }
    uploadTable(m_labelRowsTex, l.rows, l.entries, labels::kMaxRows);
    m_labelRows = l.rows;
    m_labelEntries = l.entries;
    m_labelRowsLength = -1.f;
    // The value mapping and table size the shaders' tableCoordAt reads, for a row's length.
    m_table.assign(std::size_t(l.entries), Rgba{});
    m_mapping = TableMapping::of(l.axis.range, l.entries, m_dataRange);
    m_labelRowDrawn.assign(labels::kMaxRows, false);
    for (int r = 1; r < labels::kMaxRows; ++r)
        for (int e = 0; e < l.entries && !m_labelRowDrawn[std::size_t(r)]; ++e) m_labelRowDrawn[std::size_t(r)] = l.at(r, e).a > 0.f;
    m_classification = kLabelMap;
    m_occupancyDirty = true;
}

std::vector<std::uint8_t> GlVolumeRenderer::labelOccupancy() const {
    const auto& b = m_blocks->blocks();
    const int bs = m_blocks->blockSize();
    const auto& d = m_volumeDims;
    const auto& rm = m_labelSource->rowAndMembership();
    // A sample fades in above a membership of kFadeLow, so some corner of its cell is above it.
    const auto threshold = std::uint8_t(std::floor(labels::LabelSurface::kFadeLow * 255.f));
    std::vector<std::uint8_t> occupied(static_cast<std::size_t>(b[0]) * static_cast<std::size_t>(b[1]) * static_cast<std::size_t>(b[2]), 0);
    for (int bz = 0; bz < b[2]; ++bz)
        for (int by = 0; by < b[1]; ++by)
            for (int bx = 0; bx < b[0]; ++bx) {
                bool inside = false, drawn = false;
                for (int z = bz * bs; z <= std::min(bz * bs + bs, d[2] - 1) && !(inside && drawn); ++z)
                    for (int y = by * bs; y <= std::min(by * bs + bs, d[1] - 1) && !(inside && drawn); ++y)
                        for (int x = bx * bs; x <= std::min(bx * bs + bs, d[0] - 1); ++x) {
                            const auto& v = rm[std::size_t(x) + std::size_t(d[0]) * (std::size_t(y) + std::size_t(d[1]) * std::size_t(z))];
                            inside = inside || v[1] >= threshold;
                            drawn = drawn || m_labelRowDrawn[v[0]];
                        }
                occupied[std::size_t(bx) + std::size_t(b[0]) * (std::size_t(by) + std::size_t(b[1]) * std::size_t(bz))] = inside && drawn ? 255 : 0;
            }
    return occupied;
}

bool GlVolumeRenderer::canDraw() const { return m_ready && m_hasVolume && m_classification >= 0; }

void GlVolumeRenderer::ensureFullTable(float lengthVoxels) {
    if (!m_fullDirty && m_fullTex && std::abs(m_fullLength - lengthVoxels) < 1e-6f) return;
    // Rebuilt on every TF change and sample distance: O(n^2), about 2 ms for 256 entries.
    const FullPreIntegrationTable full = FullPreIntegrationTable::build(m_table, lengthVoxels);
    if (!m_fullTex) glGenTextures(1, &m_fullTex);
    glBindTexture(GL_TEXTURE_2D, m_fullTex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, full.size(), full.size(), 0, GL_RGBA, GL_FLOAT, full.entries().data());
    for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glTexParameteri(GL_TEXTURE_2D, p, GL_LINEAR);
    for (GLenum p : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T}) glTexParameteri(GL_TEXTURE_2D, p, GL_CLAMP_TO_EDGE);
    m_fullLength = lengthVoxels;
    m_fullDirty = false;
}

void GlVolumeRenderer::ensureCorrectedTable(float lengthVoxels) {
    if (m_correctedTex && std::abs(m_correctedLength - lengthVoxels) < 1e-6f) return;
    // The ray caster's post-classified lookups: the opacity corrected for the sample distance
    // once per table entry instead of a pow() per sample.
    std::vector<Rgba> corrected = m_table;
    for (auto& c : corrected) c.a = c.a > 0.f ? 1.f - std::pow(1.f - std::min(c.a, 0.9999f), lengthVoxels) : 0.f;
    if (!m_correctedTex) glGenTextures(1, &m_correctedTex);
    glBindTexture(GL_TEXTURE_2D, m_correctedTex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, GLsizei(corrected.size()), 1, 0, GL_RGBA, GL_FLOAT, corrected.data());
    for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glTexParameteri(GL_TEXTURE_2D, p, GL_LINEAR);
    for (GLenum p : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T}) glTexParameteri(GL_TEXTURE_2D, p, GL_CLAMP_TO_EDGE);
    m_correctedLength = lengthVoxels;
}

void GlVolumeRenderer::ensureCorrectedLabelRows(float lengthVoxels) {
    if (m_labelRowsCorrectedTex && std::abs(m_labelRowsLength - lengthVoxels) < 1e-6f) return;
    // As the 1D table's: each row's opacity corrected for the sample distance once per entry (the
    // surface's fade multiplies it afterwards, CpuRenderer.cpp: renderLabelMap).
    std::vector<Rgba> corrected = m_labelRows;
    for (auto& c : corrected) c.a = c.a > 0.f ? 1.f - std::pow(1.f - std::min(c.a, 0.9999f), lengthVoxels) : 0.f;
    uploadTable(m_labelRowsCorrectedTex, corrected, m_labelEntries, labels::kMaxRows);
    m_labelRowsLength = lengthVoxels;
}

bool GlVolumeRenderer::useFloatTexels(std::size_t voxels) { return qgetenv("TFD_GL_TEXELS") == "float" && voxels <= kHardwareNormalsLimit; }

bool GlVolumeRenderer::useNormalTexture(std::size_t voxels, bool software) {
    const QByteArray forced = qgetenv("TFD_GL_NORMALS");
    if (forced == "shader") return false;
    if (voxels > kHardwareNormalsLimit) return false;
    if (forced == "texture" || !software) return true;
    if (voxels > kSoftwareNormalsLimit) return false;
    const std::size_t free = availableMemory();
    return free == 0 || 4 * voxels <= free / 8;
}

bool GlVolumeRenderer::normalsWanted() const {
    return useNormalTexture(std::size_t(m_volumeDims[0]) * std::size_t(m_volumeDims[1]) * std::size_t(m_volumeDims[2]), m_softwareRasteriser);
}

std::vector<GlVolumeRenderer::MemoryUse> GlVolumeRenderer::plannedTextures(const Volume& volume, bool software, int maxSide) {
    std::vector<MemoryUse> items;
    if (volume.fieldCount() == 0) return items;
    const std::uint64_t side = std::uint64_t(maxSide);
    const TextureVolume layout = TextureVolume::layout(volume, maxSide, std::min<std::uint64_t>(side * side * side, std::uint64_t(1) << 30));
    const std::size_t n = layout.voxelCount();
    const bool floatTexels = useFloatTexels(n);
    const NativeTexels native = !layout.downsampled() && !floatTexels ? NativeTexels::of(volume.primary()) : NativeTexels{};
    QString format = QStringLiteral("R16");
    std::size_t texel = 2;
    if (floatTexels)
        format = QStringLiteral("R32F"), texel = 4;
    else if (native.format == NativeTexels::Format::UNorm8)
        format = QStringLiteral("R8"), texel = 1;
    else if (native.format == NativeTexels::Format::SNorm16)
        format = QStringLiteral("R16_SNORM");
    items.push_back({QStringLiteral("value texture (%1)").arg(format), n * texel});
    if (useNormalTexture(n, software)) items.push_back({QStringLiteral("normal texture (RGBA8, shaded frames)"), n * 4});
    if (layout.downsampled()) items.push_back({QStringLiteral("renderer's own words (downsampled)"), n * 2, false});
    // The field's normalised16() cache: the words path at full size (a downsampled texture is
    // filtered from the field itself).
    if (!layout.downsampled() && native.format == NativeTexels::Format::None)
        items.push_back({QStringLiteral("normalised 16-bit copy of the field"), volume.voxelCount() * 2, false});
    return items;
}

bool GlVolumeRenderer::ensureNormals() {
    if (m_normalsReady) return true;
    if (!m_normalTextureWanted || (!m_words && !m_nativeSource)) return false;
    texture3D(m_normalTex, GL_RGBA8, m_volumeDims, GL_RGBA, GL_UNSIGNED_BYTE, nullptr, GL_LINEAR);
    for (int z = 0; z < m_volumeDims[2]; z += kNormalSlab) {
        const int z1 = std::min(z + kNormalSlab, m_volumeDims[2]);
        const auto normals = m_words ? gradientNormals(m_words, m_volumeDims, m_textureSpacing, z, z1)
                                     : gradientNormals(*m_nativeSource, m_volumeDims, m_textureSpacing, z, z1);
        glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z, m_volumeDims[0], m_volumeDims[1], z1 - z, GL_RGBA, GL_UNSIGNED_BYTE, normals.data());
    }
    m_normalsReady = true;
    return true;
}

std::vector<GlVolumeRenderer::MemoryUse> GlVolumeRenderer::textureMemory() const {
    auto bytesOf = [&](GLuint name) {
        const auto it = m_textureBytes.find(name);
        return name && it != m_textureBytes.end() ? it->second : std::size_t(0);
    };
    std::vector<MemoryUse> items;
    auto add = [&](const char* what, std::size_t bytes, bool texture = true) {
        if (bytes) items.push_back({QString::fromLatin1(what), bytes, texture});
    };
    // English here (the CLI's output); the app shows them through QCoreApplication::translate
    // with this context.
    add(QT_TRANSLATE_NOOP("tfd::gl::GlVolumeRenderer", "value texture"), bytesOf(m_volumeTex));
    add(QT_TRANSLATE_NOOP("tfd::gl::GlVolumeRenderer", "normal texture"), m_normalsReady ? bytesOf(m_normalTex) : 0);
    add(QT_TRANSLATE_NOOP("tfd::gl::GlVolumeRenderer", "attribute texture"), bytesOf(m_attrTex));
    add(QT_TRANSLATE_NOOP("tfd::gl::GlVolumeRenderer", "per-voxel colour texture"), bytesOf(m_rgbaTex));
    add(QT_TRANSLATE_NOOP("tfd::gl::GlVolumeRenderer", "map-coordinate texture"), bytesOf(m_coordTex));
    add(QT_TRANSLATE_NOOP("tfd::gl::GlVolumeRenderer", "label texture"), bytesOf(m_labelTex) + bytesOf(m_labelNormalTex));
    add(QT_TRANSLATE_NOOP("tfd::gl::GlVolumeRenderer", "empty-space distance map"), bytesOf(m_emptyDistanceTex));
    add(QT_TRANSLATE_NOOP("tfd::gl::GlVolumeRenderer", "block value ranges"), bytesOf(m_blockRangeTex));
    add(QT_TRANSLATE_NOOP("tfd::gl::GlVolumeRenderer", "occlusion and shadow grid"), m_illumGrid ? bytesOf(m_illumTex) : 0);
    add(QT_TRANSLATE_NOOP("tfd::gl::GlVolumeRenderer", "renderer's own words (downsampled or converted)"),
        m_ownedWords.capacity() * sizeof(std::uint16_t), false);
    return items;
}

void GlVolumeRenderer::updateOccupancy() {
    if (!m_occupancyDirty || !m_blocks) return;
    std::vector<std::uint8_t> occupied;
    if (m_classification == kTable1D)
        occupied = m_blocks->occupancy(m_table, m_mapping.scale, m_mapping.offset);
    else if (m_classification == kTable2D && m_attrBlocks)
        occupied = m_blocks->occupancy2D(*m_attrBlocks, m_table2, m_table2Size.width(), m_table2Size.height(), m_table2Mapping[0],
                                         m_table2Mapping[1]);
    else if (m_classification == kLabelMap && m_labelSource)
        occupied = labelOccupancy();
    else
        return;
    m_occupancyDirty = false;
    // Most TF edits (colours, opacities above zero) leave the occupied blocks as they were: then
    // the distance map (25 ms on a 512^3 volume) is not rebuilt.
    if (occupied == m_occupied) return;
    const auto& b = m_blocks->blocks();
    const auto distance = m_blocks->distanceToOccupied(occupied);
    texture3D(m_emptyDistanceTex, GL_R8, {b[0], b[1], b[2]}, GL_RED, GL_UNSIGNED_BYTE, distance.data(), GL_NEAREST);
    m_occupied = std::move(occupied);
}

float GlVolumeRenderer::projectionStart(BlendMode mode) const {
    // The run of transparent entries from the bottom (MIP) or the top (MinIP) of the 1D table: an
    // extreme inside it draws the background, as the run's last entry does (the interpolation
    // between two transparent entries is transparent).
    const int n = int(m_table.size());
    if (mode == BlendMode::Maximum) {
        int last = -1;
        while (last + 1 < n && m_table[std::size_t(last + 1)].a <= 0.f) ++last;
        return last < 0 ? -1.f : (float(last) + 0.5f) / float(n);
    }
    int first = n;
    while (first - 1 >= 0 && m_table[std::size_t(first - 1)].a <= 0.f) --first;
    return first >= n ? 2.f : (float(first) + 0.5f) / float(n);
}

std::pair<int, int> GlVolumeRenderer::mostSamplersInAVariant() {
    int most = 0;
    for (const auto& [key, program] : m_programs) {
        const GLuint id = program->programId();
        GLint uniforms = 0;
        glGetProgramiv(id, GL_ACTIVE_UNIFORMS, &uniforms);
        int samplers = 0;
        for (GLint i = 0; i < uniforms; ++i) {
            std::array<GLchar, 128> name{};
            GLint size = 0;
            GLenum type = 0;
            glGetActiveUniform(id, GLuint(i), GLsizei(name.size()), nullptr, &size, &type, name.data());
            samplers += type == GL_SAMPLER_2D || type == GL_SAMPLER_3D || type == GL_SAMPLER_CUBE ? size : 0;
        }
        most = std::max(most, samplers);
    }
    return {most, int(m_programs.size())};
}

void GlVolumeRenderer::bindTextures(GLuint table, GLuint labelRows) {
    const std::array<std::pair<GLenum, GLuint>, 18> units{{{GL_TEXTURE_3D, m_volumeTex},
                                                           {GL_TEXTURE_2D, table},
                                                           {GL_TEXTURE_2D, m_cumTex},
                                                           {GL_TEXTURE_3D, m_coordTex},
                                                           {GL_TEXTURE_2D, m_mapTex},
                                                           {GL_TEXTURE_CUBE_MAP, m_mapCube},
                                                           {GL_TEXTURE_3D, m_rgbaTex},
                                                           {GL_TEXTURE_2D, m_fullTex},
                                                           {GL_TEXTURE_3D, m_emptyDistanceTex},
                                                           {GL_TEXTURE_3D, m_normalTex},
                                                           {GL_TEXTURE_3D, m_attrTex},
                                                           {GL_TEXTURE_2D, m_table2Tex},
                                                           {GL_TEXTURE_3D, m_blockRangeTex},
                                                           {GL_TEXTURE_3D, m_illumTex},
                                                           {GL_TEXTURE_2D, m_centroidTex},
                                                           {GL_TEXTURE_3D, m_labelTex},
                                                           {GL_TEXTURE_3D, m_labelNormalTex},
                                                           {GL_TEXTURE_2D, labelRows}}};
    for (std::size_t i = 0; i < units.size(); ++i) {
        glActiveTexture(GLenum(GL_TEXTURE0 + i));
        glBindTexture(units[i].first, units[i].second);
    }
    glActiveTexture(GL_TEXTURE0);
}

void GlVolumeRenderer::setCommonUniforms(QOpenGLShaderProgram& program, const RenderSettings& s) {
    program.setUniformValue("halfExtent", m_halfExtent);
    program.setUniformValue("spacing", m_textureSpacing);
    program.setUniformValue("texelStep", QVector3D(m_textureSpacing.x() / (2.f * m_halfExtent.x()), m_textureSpacing.y() / (2.f * m_halfExtent.y()),
                                                   m_textureSpacing.z() / (2.f * m_halfExtent.z())));
    // Table coordinates in texture units: entry i's centre at (i + 0.5) / n.
    const float n = float(std::max<std::size_t>(m_table.size(), 1));
    // The value texture's texels map to the normalisation by m_valueScale and m_valueOffset (1 and
    // 0 for normalised words): folded into the table mapping, so a sample costs nothing more.
    program.setUniformValue("tableScale", m_valueScale * m_mapping.scale / n);
    program.setUniformValue("tableOffset", (m_valueOffset * m_mapping.scale + m_mapping.offset + 0.5f) / n);
    program.setUniformValue("gradientScale", m_classification == kVoxelColours ? 1.f : m_valueScale);
    program.setUniformValue("tableSize", n);
    program.setUniformValue("halfTexel", 0.5f / n);
    program.setUniformValue("background", QVector3D(float(s.background.redF()), float(s.background.greenF()), float(s.background.blueF())));
    program.setUniformValue("ambient", s.lighting.ambient);
    program.setUniformValue("diffuseK", s.lighting.diffuse);
    program.setUniformValue("specularK", s.lighting.specular);
    program.setUniformValue("shininess", s.lighting.shininess);
    program.setUniformValue("table2Scale", m_table2Scale);
    program.setUniformValue("table2Offset", m_table2Offset);
    program.setUniformValue("table2HalfTexel", m_table2HalfTexel);
    program.setUniformValue("labelDims", QVector3D(float(m_volumeDims[0]), float(m_volumeDims[1]), float(m_volumeDims[2])));
    program.setUniformValue("labelsMeet", m_labelsMeet);
    // The packed value (over its field's range) to table coordinates, as tableScale and tableOffset.
    program.setUniformValue("labelValueScale", m_labelValueScale * m_mapping.scale / n);
    program.setUniformValue("labelValueOffset", (m_labelValueOffset * m_mapping.scale + m_mapping.offset + 0.5f) / n);
    const char* samplers[] = {"volumeTex",     "tfTex",    "cumTex",           "coordTex",  "mapTex",         "mapCube",
                              "rgbaTex",       "fullTex",  "emptyDistanceTex", "normalTex", "attrTex",        "table2Tex",
                              "blockRangeTex", "illumTex", "centroidTex",      "labelTex",  "labelNormalTex", "labelRowsTex"};
    for (int i = 0; i < int(std::size(samplers)); ++i) program.setUniformValue(samplers[i], i);
    // Block ranges are normalised words, not texels: the table mapping without the texel encoding.
    program.setUniformValue("blockTableScale", m_mapping.scale / n);
    program.setUniformValue("blockTableOffset", (m_mapping.offset + 0.5f) / n);
}

int GlVolumeRenderer::draw(QSize pixels, const ViewState& view, const RenderSettings& s) {
    glViewport(0, 0, pixels.width(), pixels.height());
    glClearColor(float(s.background.redF()), float(s.background.greenF()), float(s.background.blueF()), 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!canDraw()) return 0;
    const float step = std::clamp(s.stepVoxels, 0.05f, 16.f);
    const float scale = std::clamp(s.resolutionScale, 0.1f, 1.f);
    const QSize scaled = scale < 1.f ? QSize(std::max(1, int(std::lround(float(pixels.width()) * scale))),
                                             std::max(1, int(std::lround(float(pixels.height()) * scale))))
                                     : pixels;
    // The slicer always draws into the scratch target (8 bits would lose its faint slices); the
    // ray caster only when drawing at a reduced resolution.
    const bool scratch = s.backend == Backend::Slicer || scaled != pixels;
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    if (scratch) {
        bindScratch(scaled);
        glViewport(0, 0, scaled.width(), scaled.height());
        glClear(GL_COLOR_BUFFER_BIT);
    }
    int slices = 0;
    // A projection is the ray caster's, whichever back-end composites.
    const bool projection = s.blend != BlendMode::Composite && m_classification == kTable1D;
    if (s.backend == Backend::Slicer && !projection)
        slices = drawSlices(scaled, view, s, step);
    else
        drawRays(scaled, view, s, step);
    if (scratch) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, m_accumFbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(target));
        glBlitFramebuffer(0, 0, scaled.width(), scaled.height(), 0, 0, pixels.width(), pixels.height(), GL_COLOR_BUFFER_BIT,
                          scaled == pixels ? GL_NEAREST : GL_LINEAR);
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
        glViewport(0, 0, pixels.width(), pixels.height());
    }
    return slices;
}

bool GlVolumeRenderer::supportsVisibility() {
    if (!m_visibilitySupported) {
        const QOpenGLContext* context = QOpenGLContext::currentContext();
        const bool storage = context &&
                             (context->format().version() >= qMakePair(4, 3) || (context->hasExtension("GL_ARB_shader_storage_buffer_object") &&
                                                                                 context->hasExtension("GL_ARB_shader_atomic_counters")));
        // The variant must also compile: a driver that reports 4.3 and fails is treated as without.
        m_visibilitySupported = storage && program(Backend::RayCast, 0, false, false, false, false, 0, false, true) != nullptr;
    }
    return *m_visibilitySupported;
}

VisibilityHistogram GlVolumeRenderer::measureVisibility(QSize pixels, const ViewState& view, const RenderSettings& s) {
    if (!canDraw() || !m_litClassification || !m_litVolume || !supportsVisibility()) return {};
    VisibilityHistogram histogram = visibilityBinning(*m_litVolume, *m_litClassification);
    if (histogram.isEmpty()) return {};
    pixels = QSize(std::max(1, pixels.width()), std::max(1, pixels.height()));
    const std::size_t bins = histogram.bins.size();
    // Fixed point: all the pixels' opacity together fits 31 bits (and a sample of 1e-4 opacity
    // still counts hundreds of units at 512 x 512).
    const float units = float(std::min(double(1u << 31) / double(pixels.width()) / double(pixels.height()), double(1 << 24)));
    const std::vector<GLuint> zero(bins + 1, 0u);
    if (!m_visibilityBuffer) glGenBuffers(1, &m_visibilityBuffer);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, m_visibilityBuffer);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(zero.size() * sizeof(GLuint)), zero.data(), GL_DYNAMIC_READ);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, m_visibilityBuffer);
    GLint target = 0, viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    glGetIntegerv(GL_VIEWPORT, viewport);
    bindScratch(pixels);
    glViewport(0, 0, pixels.width(), pixels.height());
    glClear(GL_COLOR_BUFFER_BIT);
    const VisibilityPass pass{histogram.width, histogram.height, units};
    drawRays(pixels, view, s, std::clamp(s.stepVoxels, 0.05f, 16.f), &pass);
    QOpenGLContext::currentContext()->extraFunctions()->glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<GLuint> counts(bins + 1, 0u);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(counts.size() * sizeof(GLuint)), counts.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    for (std::size_t i = 0; i < bins; ++i) histogram.bins[i] = double(counts[i]) / double(units);
    histogram.accumulatedAlpha = double(counts[bins]) / double(units);
    histogram.pixels = pixels;
    return histogram;
}

void GlVolumeRenderer::bindScratch(QSize pixels) {
    if (m_accumSize != pixels) {
        if (!m_accumFbo) glGenFramebuffers(1, &m_accumFbo);
        if (!m_accumTex) glGenTextures(1, &m_accumTex);
        glBindTexture(GL_TEXTURE_2D, m_accumTex);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, pixels.width(), pixels.height(), 0, GL_RGBA, GL_FLOAT, nullptr);
        for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glTexParameteri(GL_TEXTURE_2D, p, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, m_accumFbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_accumTex, 0);
        m_accumSize = pixels;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, m_accumFbo);
}

void GlVolumeRenderer::setViewUniforms(QOpenGLShaderProgram& program, const ViewState& view, const RenderSettings& s) const {
    // The light kit for this camera.
    const std::vector<Lighting::Resolved> lights = s.lighting.resolve(view.camera.rotationMatrix());
    std::array<QVector3D, 4> directions{}, colours{};
    std::array<GLint, 4> atEye{};
    const int lightCount = std::min<int>(int(lights.size()), 4);
    for (int i = 0; i < lightCount; ++i) {
        directions[std::size_t(i)] = lights[std::size_t(i)].toLight;
        colours[std::size_t(i)] = lights[std::size_t(i)].colour;
        atEye[std::size_t(i)] = lights[std::size_t(i)].atEye;
    }
    program.setUniformValue("lightCount", lightCount);
    program.setUniformValueArray("lightDirs", directions.data(), 4);
    program.setUniformValueArray("lightColours", colours.data(), 4);
    program.setUniformValueArray("lightAtEye", atEye.data(), 4);
    int keyLight = -1;
    for (int i = 0; i < lightCount; ++i)
        if (lights[std::size_t(i)].key) keyLight = i;
    program.setUniformValue("shadowLight", keyLight);
    // The enabled planes only, so the shaders loop over what cuts.
    std::array<QVector4D, ClippingPlanes::kMaxPlanes> planes{};
    int count = 0;
    for (const ClippingPlane& p : view.clipping.planes)
        if (p.enabled && count < ClippingPlanes::kMaxPlanes) planes[std::size_t(count++)] = QVector4D(p.normal.normalized(), p.offset);
    program.setUniformValue("planeCount", count);
    program.setUniformValueArray("planes", planes.data(), ClippingPlanes::kMaxPlanes);
    program.setUniformValue("planesAllRemove", view.clipping.combination == ClippingPlanes::Combination::AllRemove);
    const CropBox crop = view.crop.normalised();
    program.setUniformValue("cropEnabled", !crop.isTrivial());
    program.setUniformValue("cropKeepInside", crop.keepInside);
    program.setUniformValue("cropLower", crop.lowerMm(m_halfExtent));
    program.setUniformValue("cropUpper", crop.upperMm(m_halfExtent));
}

bool GlVolumeRenderer::ensureIllumination(const ViewState& view, const RenderSettings& s) {
    const IlluminationTerms& terms = s.lighting.illumination;
    if (!terms.any() || !m_litClassification || !m_litVolume || m_classification < 0) return false;
    // While interacting the coarse grid: a TF drag rebuilds it every frame.
    const bool interacting = s.interactive;
    IlluminationCache& cache = m_illuminationGrids[interacting ? 1 : 0];
    const std::size_t cells = interacting ? IlluminationGrid::kInteractiveCells : IlluminationGrid::kFullCells;
    if (!cache.grid || cache.cells != cells || cache.classification != m_classificationUploads || !(cache.crop == view.crop) ||
        !(cache.clipping == view.clipping)) {
        cache.grid = std::make_shared<const IlluminationGrid>(IlluminationGrid::build(*m_litVolume, *m_litClassification, view, cells));
        cache.cells = cells;
        cache.classification = m_classificationUploads;
        cache.crop = view.crop;
        cache.clipping = view.clipping;
        m_illumGrid = nullptr;
    }
    if (cache.grid->isEmpty()) return false;
    std::optional<QVector3D> key;
    if (terms.shadowAmount() > 0.f)
        for (const Lighting::Resolved& light : s.lighting.resolve(view.camera.rotationMatrix()))
            if (light.key) key = light.toLight;
    // A turn of the key light under a degree re-uses the sweep.
    const bool sameLight = key.has_value() == m_illumLight.has_value() && (!key || QVector3D::dotProduct(*key, *m_illumLight) > 0.99985f);
    if (m_illumGrid == cache.grid.get() && sameLight && m_illumTex) return true;
    const IlluminationVolume volume = IlluminationVolume::make(*cache.grid, key ? cache.grid->transmittance(*key) : std::vector<float>(),
                                                               m_halfExtent);
    texture3D(m_illumTex, GL_RG16, {volume.dims[0], volume.dims[1], volume.dims[2]}, GL_RG, GL_UNSIGNED_SHORT, volume.rg.data(), GL_LINEAR);
    m_illumGrid = cache.grid.get();
    m_illumLight = key;
    m_illumOffsets = {volume.occlusionOffset, volume.shadowOffset};
    return true;
}

void GlVolumeRenderer::setIlluminationUniforms(QOpenGLShaderProgram& program, const RenderSettings& s) const {
    program.setUniformValue("occlusionK", s.lighting.illumination.occlusionAmount());
    program.setUniformValue("shadowK", m_illumLight ? s.lighting.illumination.shadowAmount() : 0.f);
    const QVector3D mmToTexture(0.5f / m_halfExtent.x(), 0.5f / m_halfExtent.y(), 0.5f / m_halfExtent.z());
    program.setUniformValue("occlusionOffset", mmToTexture * m_illumOffsets.first);
    program.setUniformValue("shadowOffset", m_illumLight ? *m_illumLight * m_illumOffsets.second * mmToTexture : QVector3D());
}

void GlVolumeRenderer::drawRays(QSize pixels, const ViewState& view, const RenderSettings& s, float step, const VisibilityPass* tally) {
    const float aspect = float(pixels.width()) / float(std::max(1, pixels.height()));
    const QMatrix4x4 inv = (view.camera.projectionMatrix(m_radius, aspect) * view.camera.viewMatrix(m_radius)).inverted();
    // A projection reads the plain table (one value, not a path: no step correction), without
    // skipping, pre-integration or shading. Visibility is measured for compositing.
    const int blend = m_classification == kTable1D && !tally ? int(s.blend) : 0;
    const bool skipping = !blend && s.emptySpaceSkipping &&
                          (m_classification == kTable1D || m_classification == kLabelMap || (m_classification == kTable2D && m_attrBlocks)) &&
                          m_blocks;
    const int pre = m_classification == kTable1D && !blend ? int(s.preIntegration) : 0;
    const bool shading = s.shading && !blend && !tally;
    // Uploads first: they use the active texture unit, which binding then sets per unit.
    if (skipping) updateOccupancy();
    if (pre == 2) ensureFullTable(step);
    if (m_classification == kTable1D && !blend) ensureCorrectedTable(step);
    if (m_classification == kLabelMap) ensureCorrectedLabelRows(step);
    const bool normals = shading && m_classification != kVoxelColours && ensureNormals();
    const bool illumination = shading && ensureIllumination(view, s);
    QOpenGLShaderProgram* variant = program(Backend::RayCast, pre, shading, skipping, normals, s.countSamples && !tally, blend, illumination,
                                            tally != nullptr);
    m_drawFailure = variant ? QString() : m_shaderError;
    if (!variant) return;
    QOpenGLShaderProgram& program = *variant;
    program.bind();
    setCommonUniforms(program, s);
    bindTextures(m_classification == kTable1D && !blend ? m_correctedTex : m_tfTex, m_labelRowsCorrectedTex);
    program.setUniformValue("invViewProj", inv);
    program.setUniformValue("stepMm", step * m_minSpacing);
    program.setUniformValue("alphaExponent", step);
    setViewUniforms(program, view, s);
    if (illumination) setIlluminationUniforms(program, s);
    program.setUniformValue("jitter", s.jitter);
    if (tally) {
        glUniform2i(program.uniformLocation("visBinCount"), tally->width, tally->height);
        program.setUniformValue("visUnits", tally->units);
        program.setUniformValue("visValueScale", m_valueScale);
        program.setUniformValue("visValueOffset", m_valueOffset);
    }
    if (blend == int(BlendMode::Maximum) || blend == int(BlendMode::Minimum)) program.setUniformValue("projectionStart", projectionStart(s.blend));
    if (m_blocks) {
        const auto& b = m_blocks->blocks();
        program.setUniformValue("blockCount", QVector3D(float(b[0]), float(b[1]), float(b[2])));
        const float bs = float(m_blocks->blockSize());
        program.setUniformValue("blockScale", QVector3D(float(m_volumeDims[0]) / bs, float(m_volumeDims[1]) / bs, float(m_volumeDims[2]) / bs));
        program.setUniformValue("blockBias", 0.5f / bs);
    }
    glBindVertexArray(m_emptyVao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    program.release();
}

int GlVolumeRenderer::drawSlices(QSize pixels, const ViewState& view, const RenderSettings& s, float step) {
    const float aspect = float(pixels.width()) / float(std::max(1, pixels.height()));
    const QMatrix4x4 viewM = view.camera.viewMatrix(m_radius);
    const QMatrix4x4 viewProj = view.camera.projectionMatrix(m_radius, aspect) * viewM;
    const QMatrix4x4 inv = viewM.inverted();
    // The camera in the volume's frame: the panning moves the image, not the eye, in the view
    // matrix, so take the view axis through the eye's position and direction.
    const QVector3D eye = inv.map(QVector3D(0, 0, 0));
    const QVector3D forward = inv.mapVector(QVector3D(0, 0, -1)).normalized();
    const bool perspective = view.camera.perspective;
    const float sliceMm = step * m_minSpacing;

    // Proxy polygons: each slice plane (perpendicular to the view axis) cut with the box's edges,
    // the intersection points sorted around their centroid, triangulated as a fan. Back to front.
    // The box is the cropping box when it keeps its inside: no fragments outside it.
    const CropBox crop = view.crop.normalised();
    const bool cropped = !crop.isTrivial() && crop.keepInside;
    const QVector3D lo = cropped ? crop.lowerMm(m_halfExtent) : -m_halfExtent, hi = cropped ? crop.upperMm(m_halfExtent) : m_halfExtent;
    std::array<QVector3D, 8> corners;
    for (int i = 0; i < 8; ++i) corners[std::size_t(i)] = QVector3D(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
    static constexpr int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    std::array<float, 8> depth;
    float dmin = 1e30f, dmax = -1e30f;
    for (std::size_t i = 0; i < 8; ++i) {
        depth[i] = QVector3D::dotProduct(corners[i] - eye, forward);
        dmin = std::min(dmin, depth[i]);
        dmax = std::max(dmax, depth[i]);
    }
    dmin = std::max(dmin, 0.f);
    const int count = std::clamp(int(std::ceil((dmax - dmin) / sliceMm)), 1, 20000);
    QVector3D u = QVector3D::crossProduct(forward, std::abs(forward.x()) < 0.9f ? QVector3D(1, 0, 0) : QVector3D(0, 1, 0)).normalized();
    QVector3D v = QVector3D::crossProduct(forward, u);
    std::vector<float> vertices;
    vertices.reserve(std::size_t(count) * 12 * 3);
    for (int j = count - 1; j >= 0; --j) {
        const float d = dmin + (float(j) + 0.5f) * sliceMm;
        std::array<QVector3D, 6> points;
        int n = 0;
        for (const auto& e : edges) {
            const float da = depth[std::size_t(e[0])] - d, db = depth[std::size_t(e[1])] - d;
            if ((da < 0.f) == (db < 0.f) || n == 6) continue;
            const float t = da / (da - db);
            points[std::size_t(n++)] = corners[std::size_t(e[0])] + (corners[std::size_t(e[1])] - corners[std::size_t(e[0])]) * t;
        }
        if (n < 3) continue;
        QVector3D centre;
        for (int i = 0; i < n; ++i) centre += points[std::size_t(i)];
        centre /= float(n);
        std::array<float, 6> angle;
        for (int i = 0; i < n; ++i) {
            const QVector3D r = points[std::size_t(i)] - centre;
            angle[std::size_t(i)] = std::atan2(QVector3D::dotProduct(r, v), QVector3D::dotProduct(r, u));
        }
        std::array<int, 6> order{0, 1, 2, 3, 4, 5};
        std::sort(order.begin(), order.begin() + n, [&](int a, int b) { return angle[std::size_t(a)] < angle[std::size_t(b)]; });
        for (int i = 1; i + 1 < n; ++i)
            for (int k : {order[0], order[std::size_t(i)], order[std::size_t(i) + 1]}) {
                const QVector3D& q = points[std::size_t(k)];
                vertices.insert(vertices.end(), {q.x(), q.y(), q.z()});
            }
    }
    const int pre = m_classification == kTable1D ? int(s.preIntegration) : 0;
    if (pre == 2) ensureFullTable(step);
    const bool normals = s.shading && m_classification != kVoxelColours && ensureNormals();
    const bool illumination = s.shading && ensureIllumination(view, s);
    QOpenGLShaderProgram* variant = program(Backend::Slicer, pre, s.shading, false, normals, false, 0, illumination);
    m_drawFailure = variant ? QString() : m_shaderError;
    if (!variant) return 0;
    QOpenGLShaderProgram& program = *variant;
    program.bind();
    setCommonUniforms(program, s);
    bindTextures(m_tfTex, m_labelRowsTex);
    program.setUniformValue("viewProj", viewProj);
    program.setUniformValue("eye", eye);
    program.setUniformValue("forward", forward);
    program.setUniformValue("perspective", perspective);
    program.setUniformValue("sliceMm", sliceMm);
    program.setUniformValue("sliceVoxels", step);
    setViewUniforms(program, view, s);
    if (illumination) setIlluminationUniforms(program, s);
    glBindVertexArray(m_sliceVao);
    glBindBuffer(GL_ARRAY_BUFFER, m_sliceVbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STREAM_DRAW);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // back to front: C = C_s (premultiplied) + (1 - a_s) C_d
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size() / 3));
    glDisable(GL_BLEND);
    glBindVertexArray(0);
    program.release();
    return count;
}

}  // namespace tfd::gl
