#include "gpu/octree/brick_pool.hpp"

#include <string>

namespace svogi {

namespace {

GlTexture makePoolTexture(const std::string& label, std::uint32_t bricksPerAxis, GLenum format) {
    const int size = static_cast<int>(3 * bricksPerAxis);
    return GlTexture(GlTextureDesc{.label = label,
                                   .target = GL_TEXTURE_3D,
                                   .format = format,
                                   .width = size,
                                   .height = size,
                                   .depth = size});
}

}  // namespace

BrickPool::BrickPool(const char* label, std::uint32_t bricksPerAxis, BrickFormat format)
    : m_format(format), m_bricksPerAxis(bricksPerAxis) {
    const bool compact = format == BrickFormat::Compact;
    m_colour = makePoolTexture(label, bricksPerAxis, compact ? GL_RGB9_E5 : GL_RGBA16F);
    if (!compact)
        return;
    const std::string opacityLabel = std::string(label) + "_opacity";
    m_opacity = makePoolTexture(opacityLabel, bricksPerAxis, GL_R16);
    m_colourCodes = m_colour.view(GL_R32UI, std::string(label) + "_codes");
    m_opacityCodes = m_opacity.view(GL_R16UI, opacityLabel + "_codes");
}

void BrickPool::clear() {
    if (!m_colourCodes) {
        m_colour.clear(0, GL_RGBA, GL_FLOAT);
        return;
    }
    m_colourCodes.clear(0, GL_RED_INTEGER, GL_UNSIGNED_INT);
    m_opacityCodes.clear(0, GL_RED_INTEGER, GL_UNSIGNED_SHORT);
}

void BrickPool::bindImages(unsigned colourUnit, unsigned opacityUnit) const {
    if (!m_colourCodes) {
        m_colour.bindImage(colourUnit, 0, GL_WRITE_ONLY);
        return;
    }
    m_colourCodes.bindImage(colourUnit, 0, GL_WRITE_ONLY);
    m_opacityCodes.bindImage(opacityUnit, 0, GL_WRITE_ONLY);
}

void BrickPool::bindSamplers(unsigned colourUnit, unsigned opacityUnit) const {
    m_colour.bindUnit(colourUnit);
    if (m_opacity)
        m_opacity.bindUnit(opacityUnit);
}

std::vector<glm::vec4> BrickPool::downloadTexels() const {
    if (!m_opacity)
        return m_colour.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
    const std::vector<float> rgb = m_colour.downloadValues<float>(GL_RGB, GL_FLOAT);
    const std::vector<float> a = m_opacity.downloadValues<float>(GL_RED, GL_FLOAT);
    std::vector<glm::vec4> texels(a.size());
    for (std::size_t i = 0; i < texels.size(); ++i)
        texels[i] = glm::vec4(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2], a[i]);
    return texels;
}

}  // namespace svogi
