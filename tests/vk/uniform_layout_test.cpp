// tests/vk/uniform_layout_test.cpp -- the Vulkan port's shader interfaces against their C++
// side (the kit's port/frame_uniforms.h and port/device_data.h, ports/vk/push_constants.h),
// read out of the SPIR-V that glslc made: every member's Offset, every array's ArrayStride and
// every matrix's MatrixStride of the frame's uniform block and of each push-constant block, in
// every stage that declares them. std140 and std430 are where a port's bytes and its shader's
// disagree without an error (docs/porting.md, the port author's checklist); this is the check
// that they agree.
#include <doctest/doctest.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "glint/port/device_data.h"
#include "glint/port/frame_uniforms.h"
#include "vk/push_constants.h"
#include "vk/spirv.h"

namespace {

using glint_vk::Shader;

// What the SPIR-V says of one struct type: its members' names, offsets and the array or
// matrix strides of their types.
struct SpirvStruct {
  std::vector<std::string> names;
  std::vector<int64_t> offsets, array_strides, matrix_strides;  // -1 where not decorated
};

std::string literal(std::span<const uint32_t> words) {
  std::string s;
  for (uint32_t w : words)
    for (int k = 0; k < 4; ++k) {
      const char c = char((w >> (8 * k)) & 0xff);
      if (c == '\0') return s;
      s += c;
    }
  return s;
}

// The struct type named `block` (OpName) in `code`; empty names when there is none.
SpirvStruct find_struct(std::span<const uint32_t> code, const std::string& block) {
  enum : uint32_t {
    kOpName = 5,
    kOpMemberName = 6,
    kOpTypeStruct = 30,
    kOpDecorate = 71,
    kOpMemberDecorate = 72,
    kArrayStride = 6,
    kMatrixStride = 7,
    kOffset = 35,
  };
  REQUIRE(code.size() > 5);
  REQUIRE(code[0] == 0x07230203u);  // the SPIR-V magic number
  std::map<uint32_t, std::string> names;
  std::map<std::pair<uint32_t, uint32_t>, std::string> member_names;
  std::map<std::pair<uint32_t, uint32_t>, int64_t> offsets, matrix_strides;
  std::map<uint32_t, int64_t> array_strides;
  std::map<uint32_t, std::vector<uint32_t>> struct_members;
  for (size_t i = 5; i < code.size();) {
    const uint32_t op = code[i] & 0xffff, count = code[i] >> 16;
    if (count == 0 || i + count > code.size()) FAIL("malformed SPIR-V at word " << i);
    const std::span<const uint32_t> w = code.subspan(i, count);
    if (op == kOpName) names[w[1]] = literal(w.subspan(2));
    if (op == kOpMemberName) member_names[{w[1], w[2]}] = literal(w.subspan(3));
    if (op == kOpTypeStruct) struct_members[w[1]].assign(w.begin() + 2, w.end());
    if (op == kOpDecorate && w[2] == kArrayStride) array_strides[w[1]] = w[3];
    if (op == kOpMemberDecorate && w[3] == kOffset) offsets[{w[1], w[2]}] = w[4];
    if (op == kOpMemberDecorate && w[3] == kMatrixStride) matrix_strides[{w[1], w[2]}] = w[4];
    i += count;
  }
  SpirvStruct s;
  for (const auto& [id, members] : struct_members) {
    if (names[id] != block) continue;
    for (uint32_t m = 0; m < members.size(); ++m) {
      s.names.push_back(member_names[{id, m}]);
      const auto off = offsets.find({id, m});
      s.offsets.push_back(off == offsets.end() ? -1 : off->second);
      const auto ms = matrix_strides.find({id, m});
      s.matrix_strides.push_back(ms == matrix_strides.end() ? -1 : ms->second);
      const auto as = array_strides.find(members[m]);
      s.array_strides.push_back(as == array_strides.end() ? -1 : as->second);
    }
  }
  return s;
}

// One member as the C++ side lays it out: offset, and the stride of its array elements or
// matrix columns (-1 for neither).
struct Expected {
  std::string name;
  int64_t offset, array_stride = -1, matrix_stride = -1;
};

void check_block(Shader shader, const std::string& block, const std::vector<Expected>& expected) {
  CAPTURE(glint_vk::shader_file(shader));
  CAPTURE(block);
  const SpirvStruct s = find_struct(glint_vk::spirv(shader), block);
  REQUIRE(s.names.size() == expected.size());
  for (size_t m = 0; m < expected.size(); ++m) {
    CAPTURE(expected[m].name);
    CHECK(s.names[m] == expected[m].name);
    CHECK(s.offsets[m] == expected[m].offset);
    CHECK(s.array_strides[m] == expected[m].array_stride);
    CHECK(s.matrix_strides[m] == expected[m].matrix_stride);
  }
}

#define AT(type, member) int64_t(offsetof(type, member))

std::vector<Expected> frame_block() {
  using glint::port::FrameUniforms;
  return {{"clip_from_object", AT(FrameUniforms, clip_from_object), -1, 16},
          {"world_from_object", AT(FrameUniforms, world_from_object), -1, 16},
          {"normal_from_object", AT(FrameUniforms, normal_from_object), -1,
           int64_t(sizeof(FrameUniforms::normal_from_object[0]))},
          {"light_count", AT(FrameUniforms, light_count)},
          {"light_point", AT(FrameUniforms, light_point), sizeof(glint::port::Std140Int)},
          {"light_vector", AT(FrameUniforms, light_vector), sizeof(glint::port::Std140Vec3)},
          {"light_color", AT(FrameUniforms, light_color), sizeof(glint::port::Std140Vec3)},
          {"orthographic", AT(FrameUniforms, orthographic)},
          {"eye_world", AT(FrameUniforms, eye_world)},
          {"to_eye", AT(FrameUniforms, to_eye)},
          {"albedo", AT(FrameUniforms, albedo)},
          {"k_a", AT(FrameUniforms, k_a)},
          {"k_d", AT(FrameUniforms, k_d)},
          {"k_s", AT(FrameUniforms, k_s)},
          {"shininess", AT(FrameUniforms, shininess)},
          {"ramp_count", AT(FrameUniforms, ramp_count)},
          {"ramp_threshold", AT(FrameUniforms, ramp_threshold), sizeof(glint::port::Std140Float)},
          {"ramp_level", AT(FrameUniforms, ramp_level), sizeof(glint::port::Std140Float)},
          {"cartoon_specular", AT(FrameUniforms, cartoon_specular)}};
}

}  // namespace

TEST_CASE("the frame's uniform block is FrameUniforms in every stage that reads it") {
  for (Shader s : {Shader::kSurfaceVert, Shader::kPhongFrag, Shader::kCartoonFrag,
                   Shader::kGouraudVert, Shader::kHighlightVert})
    check_block(s, "Frame", frame_block());
}

TEST_CASE("the push-constant blocks are ProjectorPush, ResolvePush and SearchUniforms") {
  using glint::port::SearchUniforms;
  using glint_vk::ProjectorPush;
  using glint_vk::ResolvePush;
  const std::vector<Expected> projector = {
      {"projector_clip_from_object", AT(ProjectorPush, projector_clip_from_object), -1, 16},
      {"tint", AT(ProjectorPush, tint)}};
  check_block(Shader::kHighlightVert, "Projector", projector);
  check_block(Shader::kHighlightFrag, "Projector", projector);
  check_block(Shader::kResolveComp, "Resolve", {{"size", AT(ResolvePush, width)}});
  check_block(Shader::kPointsComp, "Search",
              {{"light_vector", AT(SearchUniforms, light_vector)},
               {"eye_vector", AT(SearchUniforms, eye_vector)},
               {"limits", AT(SearchUniforms, limits)},
               {"triangle_count", AT(SearchUniforms, triangle_count)}});
}

TEST_CASE("every shader is SPIR-V for Vulkan 1.3 (version 1.6)") {
  for (Shader s : glint_vk::kAllShaders) {
    CAPTURE(glint_vk::shader_file(s));
    const std::span<const uint32_t> code = glint_vk::spirv(s);
    REQUIRE(code.size() > 5);
    CHECK(code[0] == 0x07230203u);
    CHECK(code[1] == 0x00010600u);
  }
}
