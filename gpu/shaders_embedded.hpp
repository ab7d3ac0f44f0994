// shaders_embedded.hpp: the SPIR-V of shaders/, compiled and validated at build time and
// embedded in the binary (the definitions are generated into the build folder).
#pragma once

#include <cstddef>

namespace arcbench::gpu::shaders {

struct spirv {
    const unsigned char* data;
    std::size_t size;
};

extern const spirv evaluate_f32;
extern const spirv evaluate_f64;
extern const spirv arclength_f32;
extern const spirv arclength_f64;
extern const spirv inverse_f32;
extern const spirv inverse_f64;
extern const spirv gauss_legendre_f32;
extern const spirv gauss_legendre_f64;

}  // namespace arcbench::gpu::shaders
