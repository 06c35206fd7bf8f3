#pragma once
// glm vectors as Python tuples of floats (and any sequence of the right length back), so that
// a material's colour reads (0.8, 0.8, 0.8) and takes [1, 0, 0].
#include <pybind11/pybind11.h>
#include <glm/glm.hpp>

namespace pybind11::detail {

template <glm::length_t N>
struct type_caster<glm::vec<N, float, glm::defaultp>> {
    using Vec = glm::vec<N, float, glm::defaultp>;
    PYBIND11_TYPE_CASTER(Vec, const_name("tuple[float, ...]"));

    bool load(handle source, bool) {
        if (!isinstance<sequence>(source) || isinstance<str>(source))
            return false;
        const sequence s = reinterpret_borrow<sequence>(source);
        if (s.size() != static_cast<std::size_t>(N))
            return false;
        for (glm::length_t i = 0; i < N; ++i) {
            const object item = s[static_cast<std::size_t>(i)];
            if (!isinstance<float_>(item) && !isinstance<int_>(item))
                return false;
            value[i] = item.cast<float>();
        }
        return true;
    }
    static handle cast(const Vec& v, return_value_policy, handle) {
        tuple t(N);
        for (glm::length_t i = 0; i < N; ++i)
            t[static_cast<std::size_t>(i)] = float_(static_cast<double>(v[i]));
        return t.release();
    }
};

}  // namespace pybind11::detail
