#pragma once
// A stage's parameters as one std140 uniform block (docs/architecture.md, "Adding a stage"): a
// struct of shaders/shared/ that C++ fills and GLSL reads, in a buffer of its own, bound at the
// struct's binding point before each dispatch. The member table (name in the program, offsetof)
// is checked against each program that reads the block when it links: a struct and its GLSL
// twin that drift apart are an error, not wrong values.

#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/shader_program.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <type_traits>

/// One row of a block's member table: the name the program gives the member (`instance.member`,
/// the block holding one struct `instance`) and its offset in the C++ struct.
#define SVOGI_UNIFORM_MEMBER(Params, instance, member) \
    ::svogi::UniformBlockMember {                      \
        instance "." #member, offsetof(Params, member) \
    }

namespace svogi {

template <class Params>
class UniformBlock {
    static_assert(std::is_trivially_copyable_v<Params>);
    static_assert(sizeof(Params) % 16 == 0, "std140 rounds a block up to 16 bytes");

  public:
    /// `block`: the block's GLSL name; `members`: every member's name and offsetof.
    UniformBlock(std::string label, GLuint binding, std::string_view block,
                 std::span<const UniformBlockMember> members)
        : m_buffer(GlBufferDesc{std::move(label), sizeof(Params)}),
          m_binding(binding),
          m_layout{block, sizeof(Params), members} {}

    /// Throws svogi::Error when `program` lays the block out otherwise
    /// (ShaderProgram::checkUniformBlock); call once, after linking.
    void check(const ShaderProgram& program) const { program.checkUniformBlock(m_layout); }

    /// Writes the values and binds the buffer at the block's binding point.
    void set(const Params& values) {
        m_buffer.uploadValues(std::span<const Params>(&values, 1));
        m_buffer.bindBase(GL_UNIFORM_BUFFER, m_binding);
    }

  private:
    GlBuffer m_buffer;
    GLuint m_binding;
    UniformBlockLayout m_layout;
};

}  // namespace svogi
