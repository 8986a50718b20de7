#pragma once
// The GL volume renderer behind the 3D view, the image export, the GL thumbnail service and
// `tfdesigner-cli bench-render`: two back-ends (single-pass ray casting, and the source system's
// view-aligned slicer) over the same textures, drawing every classification of the render
// contract (1D tables with post-classification or simplified or full pre-integration, 2D tables,
// coordinate lookups, per-voxel colours) with Blinn-Phong shading. It never sees a TF kind. It
// draws into whatever framebuffer is bound in the current context; the model never sees GL.

#include "tfd/Classification.h"
#include "tfd/CpuRenderer.h"
#include "tfd/Illumination.h"
#include "tfd/PreIntegration.h"
#include "tfd/RenderSupport.h"
#include "tfd/ViewState.h"
#include "tfd/Volume.h"

#include <QColor>
#include <QJsonObject>
#include <QOpenGLFunctions_3_3_Core>
#include <QSize>
#include <QString>
#include <QVector2D>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>

class QOpenGLShaderProgram;

namespace tfd::gl {

enum class Backend { RayCast, Slicer };
QString backendName(Backend backend);  // "raycast", "slicer"
std::optional<Backend> backendFromName(const QString& name);

enum class PreIntegrationMode { Post = 0, Simplified = 1, Full = 2 };

struct RenderSettings {
    Backend backend = Backend::RayCast;
    float stepVoxels = 0.5f;  // sample (or slice) distance in units of the smallest voxel spacing
    PreIntegrationMode preIntegration = PreIntegrationMode::Full;
    bool shading = true;
    Lighting lighting;
    bool emptySpaceSkipping = true;  // ray caster only
    bool jitter = false;             // ray caster only: a random start per pixel, hiding rings
    float resolutionScale = 1.f;     // < 1: drawn at that fraction of the size and scaled up (interaction)
    // A frame drawn while the user drags (the level of detail): occlusion and shadows read the
    // coarse grid, which a TF drag rebuilds every frame, instead of the full one.
    bool interactive = false;
    QColor background{24, 26, 32};
    // Ray caster, for tests: instead of colours, each pixel holds the number of samples its ray
    // classified, as red * 256 + green (8-bit levels): proof that skipping and early termination
    // take samples away, which the image alone cannot show.
    bool countSamples = false;
    // MIP, MinIP or average of a 1D TF's value (CpuRenderer.h); drawn by the ray caster whichever
    // back-end is chosen (the slicer composites slices). Other classifications composite.
    BlendMode blend = BlendMode::Composite;
    bool operator==(const RenderSettings&) const = default;
};

// What a session keeps of the settings (back-end, sample distance, classification, shading,
// lights, skipping, jitter, projection); fromJson starts from `fallback` for what is missing or wrong.
QJsonObject settingsToJson(const RenderSettings& settings);
RenderSettings settingsFromJson(const QJsonObject& json, const RenderSettings& fallback = {});

// The CPU reference renderer's options for the same picture: the fallback without GL and the
// tests' oracle.
RenderOptions referenceOptions(const RenderSettings& settings, QSize size);

// What thumbnails are drawn with, from the 3D view's settings (for its lighting and background):
// the ray caster with simplified pre-integration, at the CPU thumbnails' sample distance
// (thumbnailStep), shaded unless `shading` is off.
RenderSettings thumbnailSettings(const RenderSettings& view, const Volume& volume, QSize size, bool shading = true);

class GlVolumeRenderer : protected QOpenGLFunctions_3_3_Core {
public:
    GlVolumeRenderer();
    ~GlVolumeRenderer() override;  // call release() first, with the context current
    GlVolumeRenderer(const GlVolumeRenderer&) = delete;
    GlVolumeRenderer& operator=(const GlVolumeRenderer&) = delete;

    // In the current context (OpenGL 3.3 core); false with `error` set when the shaders fail.
    bool initialize(QString* error = nullptr);
    bool isInitialized() const { return m_ready; }
    void release();

    // The largest 3D texture side and voxel count the GPU takes (TFD_GL_MAX_TEXTURE_SIZE lowers
    // the side, for tests of the downsample path).
    int maxTextureSize();

    // Uploads in the current context. The volume's primary field; the notice says when it had to
    // be downsampled.
    void uploadVolume(const Volume& volume);
    void clearVolume();
    // The classification to draw over `volume` (the one uploaded). A classification that reads
    // another quantity than the uploaded one (another field, a derived attribute) uploads it.
    // `preClassifyLookups`: coordinate lookups are evaluated per voxel into an RGBA volume.
    // When it cannot be drawn, canDraw() is false and drawError() says why.
    void uploadClassification(const Volume& volume, const Classification& classification, bool preClassifyLookups = false);
    // One already validated against `volume` (InteractionState::displayedClassification): not
    // checked again.
    void uploadClassification(const Volume& volume, const ValidatedClassification& classification, bool preClassifyLookups = false);
    const QString& notice() const { return m_notice; }
    bool canDraw() const;
    const QString& drawError() const { return m_drawError; }
    // Why the last draw drew nothing although canDraw() held: a shader variant this driver did not
    // compile (its log); empty after a draw that drew.
    const QString& lastDrawFailure() const { return m_drawFailure; }

    // Draws into the bound framebuffer (viewport `pixels`). Returns the slices drawn (slicer) or
    // 0 (ray caster).
    int draw(QSize pixels, const ViewState& view, const RenderSettings& settings);

    // Visibility histograms (Visibility.h) need shader storage buffers and atomics (OpenGL 4.3 or
    // the ARB extension); without them callers measure with the CPU reference (measureVisibility).
    bool supportsVisibility();
    // The visibility histogram of the uploaded classification for the view: the ray caster's rays
    // at `pixels` (whichever back-end draws the view; unshaded, since shading changes colour and not
    // opacity), cast into the scratch target, each sample's visibility added to its bin by atomics.
    // Binned as the CPU reference bins (visibilityBinning). The bound framebuffer and viewport are
    // kept. Empty when it cannot be measured.
    VisibilityHistogram measureVisibility(QSize pixels, const ViewState& view, const RenderSettings& settings);

    // The memory the renderer holds for the uploaded volume and TF: each texture (device memory
    // on a GPU, process memory under a software rasteriser) and its own CPU copies, in bytes.
    struct MemoryUse {
        QString what;
        std::size_t bytes = 0;
        bool texture = true;  // false: the renderer's CPU copies
    };
    std::vector<MemoryUse> textureMemory() const;
    // Of the shader variants compiled so far, the most samplers one of them reads, and how many
    // variants there are: GL guarantees 16 texture units per shader stage (the renderer binds more,
    // each variant reads a few). Needs the context current.
    std::pair<int, int> mostSamplersInAVariant();
    bool isSoftwareRasteriser() const { return m_softwareRasteriser; }
    // At most `voxels` texels a volume texture (box-filtered beyond, with a notice): the thumbnail
    // service, whose small images need no full-resolution copy of a clinical scan.
    void setVoxelLimit(std::uint64_t voxels) { m_voxelLimit = std::max<std::uint64_t>(voxels, 8); }
    // What uploading `volume` (its primary field) will hold, before any GL: the same choices as
    // uploadVolume() makes, for a hardware GPU or a software rasteriser with `maxSide` texels a side.
    static std::vector<MemoryUse> plannedTextures(const Volume& volume, bool software, int maxSide = 2048);
    // The texel and normal choices (see the .cpp): R32F value texels (only when TFD_GL_TEXELS=float),
    // a precomputed normal texture.
    static bool useFloatTexels(std::size_t voxels);
    static bool useNormalTexture(std::size_t voxels, bool software);

private:
    float projectionStart(BlendMode mode) const;
    void uploadChecked(const Volume& volume, const Classification& classification, const QString& problem, bool preClassifyLookups);
    // The shaders' CLASSIFICATION values (volume_common.glsl).
    static constexpr int kTable1D = 0, kPlaneLookup = 1, kSphereLookup = 2, kVoxelColours = 3, kTable2D = 4, kLabelMap = 5;
    std::uint64_t voxelBudget();
    // The value texture (the quantity a 1D table or a 2D table's x axis reads), re-made only when
    // its source changes; the attribute texture (a 2D table's y axis).
    void uploadValues(const Volume& volume, const TableAxis& axis);
    void uploadAttribute(const Volume& volume, const TableAxis& axis);
    void uploadTable(GLuint& name, const std::vector<Rgba>& entries, int width, int height);
    void uploadTable1D(const Volume& volume, const Table1D& table);
    void uploadTable2D(const Volume& volume, const Table2D& table);
    void uploadLookup(const Volume& volume, const CoordinateLookup& lookup);
    void uploadVoxelColours(const Volume& volume, const VoxelColours& colours);
    void uploadLabelMap(const Volume& volume, const LabelMap& labels);
    // The blocks a label map can draw in: any voxel of the block (apron included) inside the
    // surface's fade, and any of a row with opacity.
    std::vector<std::uint8_t> labelOccupancy() const;
    void setCommonUniforms(QOpenGLShaderProgram& program, const RenderSettings& settings);
    // `table` at the 1D table's unit, `labelRows` at the label rows' (the ray caster's corrected ones).
    void bindTextures(GLuint table, GLuint labelRows);
    void ensureCorrectedLabelRows(float lengthVoxels);
    void ensureFullTable(float lengthVoxels);
    void ensureCorrectedTable(float lengthVoxels);
    bool normalsWanted() const;
    bool ensureNormals();
    // The value texture's normalised words, written to out[i * stride].
    void copyValueWords(std::uint16_t* out, std::size_t stride) const;
    // The value texture from m_words (R32F or R16) and its block ranges.
    void uploadWords(const TextureVolume& layout, bool floatTexels);
    void updateOccupancy();
    // The half-float scratch target (created or resized to `pixels`), bound for drawing.
    void bindScratch(QSize pixels);
    int drawSlices(QSize pixels, const ViewState& view, const RenderSettings& settings, float stepVoxels);
    // The histogram a ray-cast pass fills: its bins and its fixed-point units per unit of opacity.
    struct VisibilityPass {
        int width = 0, height = 0;
        float units = 0.f;
    };
    void drawRays(QSize pixels, const ViewState& view, const RenderSettings& settings, float stepVoxels, const VisibilityPass* tally = nullptr);
    // The clipping planes, the cropping box and the light kit for the view's camera, as the
    // shaders name them.
    void setViewUniforms(QOpenGLShaderProgram& program, const ViewState& view, const RenderSettings& settings) const;
    // Ambient occlusion and shadows: the grid for this frame (the coarse one while interacting),
    // rebuilt when the classification or the cut changed, swept again when the key light turned,
    // and uploaded to illumTex. False when the frame draws without them.
    bool ensureIllumination(const ViewState& view, const RenderSettings& settings);
    void setIlluminationUniforms(QOpenGLShaderProgram& program, const RenderSettings& settings) const;
    GLuint texture3D(GLuint& name, GLenum internal, const Volume::Dimensions& dims, GLenum format, GLenum type, const void* data, GLint filter);

    bool m_ready = false;
    // Shader variants by back-end, classification, pre-integration, shading and skipping,
    // compiled on first use (see volume_common.glsl).
    QOpenGLShaderProgram* program(Backend backend, int preIntegration, bool shading, bool skipping, bool normals, bool counting = false,
                                  int blend = 0, bool illumination = false, bool visibility = false);
    std::map<int, std::unique_ptr<QOpenGLShaderProgram>> m_programs;
    QString m_shaderError;
    GLuint m_emptyVao = 0, m_sliceVao = 0, m_sliceVbo = 0;
    // The slicer composites hundreds of faint slices: in 8 bits most would round to nothing, so it
    // accumulates in a half-float target and blits the result into the caller's framebuffer.
    GLuint m_accumFbo = 0, m_accumTex = 0;
    QSize m_accumSize;
    GLuint m_volumeTex = 0, m_emptyDistanceTex = 0, m_blockRangeTex = 0, m_tfTex = 0, m_cumTex = 0, m_fullTex = 0, m_correctedTex = 0;
    GLuint m_coordTex = 0, m_mapTex = 0, m_mapCube = 0, m_rgbaTex = 0, m_normalTex = 0, m_attrTex = 0, m_table2Tex = 0;
    GLuint m_labelTex = 0, m_labelNormalTex = 0, m_labelRowsTex = 0;  // a label map's (row, membership), normals and tables
    bool m_labelsMeet = false;                                        // m_labelTex is RGBA8: (row, membership, other row, lower row's share)
    GLuint m_labelRowsCorrectedTex = 0;                               // the tables' opacity corrected for the ray caster's step
    std::vector<Rgba> m_labelRows;
    int m_labelEntries = 0;
    float m_labelRowsLength = -1.f;
    std::shared_ptr<const labels::LabelSurface> m_labelSource;  // what m_labelTex holds
    std::vector<bool> m_labelRowDrawn;                          // rows with some opacity
    bool m_labelValuePacked = false;                            // m_labelTex is RGBA16 with the value (rows that vary with it)
    float m_labelValueScale = 1.f;                              // the packed value over its field's range to the normalisation
    float m_labelValueOffset = 0.f;
    GLuint m_centroidTex = 0;  // running integral of u * tau (centroidTable): visibility's slab centres
    // What the value texture was made from, for the normals (computed on the first shaded frame)
    // and a 2D table's paired texture: normalised words (the source's, or m_ownedWords when
    // downsampled or converted), or the field itself when it went up in its own format.
    const std::uint16_t* m_words = nullptr;
    std::vector<std::uint16_t> m_ownedWords;
    const ScalarField* m_nativeSource = nullptr;
    const ScalarField* m_downsampledSource = nullptr;  // the field m_ownedWords were filtered from
    float m_valueScale = 1.f, m_valueOffset = 0.f;     // texel -> normalisation over m_dataRange
    bool m_softwareRasteriser = false;
    std::uint64_t m_voxelLimit = ~std::uint64_t(0);
    std::map<GLuint, std::size_t> m_textureBytes;  // by texture name, for textureMemory()
    bool m_normalsReady = false;
    bool m_normalTextureWanted = false;  // normalsWanted() at the last upload
    int m_maxTextureSize = 0;

    // The volume as uploaded.
    bool m_hasVolume = false;
    Volume::Dimensions m_fullDims{0, 0, 0};
    Volume::Dimensions m_volumeDims{0, 0, 0};      // of the textures (downsampled when too large)
    const std::uint16_t* m_valueSource = nullptr;  // what the value texture was made from
    std::shared_ptr<const DerivedField> m_valueKeep;
    const std::uint16_t* m_attrSource = nullptr;
    std::shared_ptr<const DerivedField> m_attrKeep;
    ValueRange m_attrRange;
    std::optional<BlockRanges> m_attrBlocks;
    bool m_attrPaired = false;           // attrTex is RG16: (value, attribute)
    std::uint64_t m_valueUploads = 0;    // counts value textures, so a pairing knows its own
    std::uint64_t m_attrPairedWith = 0;  // the value upload it was interleaved with
    std::vector<Rgba> m_table2;
    QSize m_table2Size;
    TableMapping m_table2Mapping[2];
    QVector3D m_halfExtent, m_textureSpacing;
    float m_minSpacing = 1.f, m_radius = 1.f;
    ValueRange m_dataRange;
    std::optional<BlockRanges> m_blocks;
    QString m_notice;

    // The classification as uploaded.
    int m_classification = -1;  // -1: nothing drawable
    QString m_drawError;
    QString m_drawFailure;
    QVector2D m_table2Scale, m_table2Offset, m_table2HalfTexel;
    std::vector<Rgba> m_table;
    TableMapping m_mapping;
    bool m_occupancyDirty = true, m_fullDirty = true;
    std::vector<std::uint8_t> m_occupied;  // the occupancy the distance map was built from (empty: none yet)
    float m_fullLength = -1.f, m_correctedLength = -1.f;
    std::shared_ptr<const DerivedField> m_coordSource;

    // What ambient occlusion and shadows are built from: the classification as given (a lookup
    // before it is evaluated per voxel) over the volume it was uploaded for.
    std::optional<Classification> m_litClassification;
    const Volume* m_litVolume = nullptr;
    std::uint64_t m_classificationUploads = 0;
    struct IlluminationCache {
        std::size_t cells = 0;
        std::uint64_t classification = 0;  // m_classificationUploads it was built for
        CropBox crop;
        ClippingPlanes clipping;
        std::shared_ptr<const IlluminationGrid> grid;
    };
    std::array<IlluminationCache, 2> m_illuminationGrids;  // at rest, interacting
    // What illumTex holds: the grid, and the key light's direction it was swept for (none: no shadows).
    const IlluminationGrid* m_illumGrid = nullptr;
    std::optional<QVector3D> m_illumLight;
    std::pair<float, float> m_illumOffsets{0.f, 0.f};  // IlluminationVolume's occlusion and shadow offsets, mm
    GLuint m_illumTex = 0;
    GLuint m_visibilityBuffer = 0;  // the visibility pass's bins (a shader storage buffer)
    std::optional<bool> m_visibilitySupported;
};

}  // namespace tfd::gl
