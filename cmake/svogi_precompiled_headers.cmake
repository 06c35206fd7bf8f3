# Precompiled headers: the standard and third-party headers most of the project's sources
# include, parsed once per target instead of once per source. The sanitized build of the test
# command spent about 6 of a test source's 15 s on gtest, nlohmann/json, fmt, glm and the
# standard library alone (docs/testing.md, "The test command's build and its time"). The sources still include what they
# use: the headers listed here only come first, so a build with -DSVOGI_PRECOMPILED_HEADERS=OFF
# compiles the same code, and does in the fuzz preset (clang, its own flags).
option(SVOGI_PRECOMPILED_HEADERS "Precompile the common standard and third-party headers" ON)

# Headers with no configuration macros of their own (stb, which expands its implementation
# under a macro in one source, stays out; Debian's tinygltf is a compiled library, so
# tiny_gltf.h is a header like any other, in svogi_core's list).
set(SVOGI_COMMON_PRECOMPILED_HEADERS
    <algorithm> <array> <chrono> <cmath> <cstddef> <cstdint> <cstdio> <cstdlib> <cstring>
    <filesystem> <fstream> <functional> <limits> <map> <memory> <optional> <random> <set>
    <span> <string> <string_view> <tuple> <utility> <vector>
    <fmt/format.h> <glm/glm.hpp> <nlohmann/json.hpp>)

# svogi_precompile_headers(TARGET [HEADER...]): the common list and the target's own extras.
function(svogi_precompile_headers target)
    if(SVOGI_PRECOMPILED_HEADERS)
        target_precompile_headers(${target} PRIVATE ${SVOGI_COMMON_PRECOMPILED_HEADERS} ${ARGN})
    endif()
endfunction()
