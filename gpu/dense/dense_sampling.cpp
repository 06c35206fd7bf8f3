#include "gpu/dense/dense_sampling.hpp"

namespace svogi {

void bindForSampling(ShaderProgram& p, const DenseVolume& volume) {
    volume.radiance.bindUnit(10);
    p.setUniform("uVolumeAnisotropic", volume.anisotropic() ? 1 : 0);
    if (volume.anisotropic())
        for (std::size_t d = 0; d < volume.directional.size(); ++d)
            volume.directional[d].bindUnit(15 + static_cast<GLuint>(d));
}

}  // namespace svogi
