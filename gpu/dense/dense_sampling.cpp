#include "gpu/dense/dense_sampling.hpp"
#include "shaders/shared/bindings.h"

namespace svogi {

void bindForSampling(const DenseVolume& volume, VolumeSamplingParams& params) {
    volume.radiance.bindUnit(SVOGI_VOLUME_RADIANCE_UNIT);
    params.anisotropic = volume.anisotropic() ? 1 : 0;
    if (volume.anisotropic())
        for (std::size_t d = 0; d < volume.directional.size(); ++d)
            volume.directional[d].bindUnit(SVOGI_VOLUME_DIRECTIONAL_UNIT + static_cast<GLuint>(d));
}

}  // namespace svogi
