// Reading glTF accessors without trusting the file: each bufferView and element range is checked
// against the buffer's actual size, so a corrupt or truncated file throws instead of reading past the end.

#include <algorithm>
#include <cstring>

#include "core/error.h"
#include "core/resource_limits.h"
#include "mesh/gltf_accessors.h"

namespace pv::mesh_detail {

namespace {

// `count` elements of `element_size` bytes, `stride` apart, starting at `data`.
struct ElementSpan {
  const unsigned char* data = nullptr;
  std::size_t count = 0;
  std::size_t stride = 0;
};

std::string accessor_where(int accessor) { return "/accessors/" + std::to_string(accessor); }

std::size_t component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// The bytes of bufferView `view` from `offset` on, holding `count` elements; throws unless the
// view lies inside its buffer and the elements inside the view. `stride_allowed` is false for
// index and sparse data, which glTF requires tightly packed.
ElementSpan checked_span(const tinygltf::Model& model, int view, std::size_t offset, std::size_t count,
                         std::size_t element_size, bool stride_allowed, const std::string& where,
                         const std::string& file) {
  auto fail = [&](const std::string& why) {
    throw InputError(file, where,
                     "cannot read mesh: " + why + "; expected an accessor inside its bufferView and buffer (glTF 2.0)");
  };
  if (view < 0 || static_cast<std::size_t>(view) >= model.bufferViews.size()) fail("bufferView out of range");
  const tinygltf::BufferView& bv = model.bufferViews[view];
  if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model.buffers.size()) fail("buffer out of range");
  const std::size_t buffer_size = model.buffers[bv.buffer].data.size();
  if (bv.byteOffset > buffer_size || bv.byteLength > buffer_size - bv.byteOffset)
    fail("bufferView " + std::to_string(view) + " extends past the end of its buffer (truncated data?)");
  const std::size_t stride = bv.byteStride == 0 ? element_size : bv.byteStride;
  if (bv.byteStride != 0 && (!stride_allowed || stride < element_size || stride > 252))
    fail("invalid byteStride " + std::to_string(bv.byteStride));
  // offset + (count - 1) * stride + element_size <= byteLength, written so that nothing overflows.
  if (count > 0) {
    if (offset > bv.byteLength || element_size > bv.byteLength - offset ||
        (count - 1) > (bv.byteLength - offset - element_size) / stride)
      fail("elements extend past the end of bufferView " + std::to_string(view));
  }
  return {model.buffers[bv.buffer].data.data() + bv.byteOffset + offset, count, stride};
}

// The element span of an accessor with the given component type and component count.
ElementSpan accessor_span(const tinygltf::Model& model, const tinygltf::Accessor& acc, std::size_t components,
                          bool stride_allowed, const std::string& where, const std::string& file) {
  return checked_span(model, acc.bufferView, acc.byteOffset, acc.count, component_size(acc.componentType) * components,
                      stride_allowed, where, file);
}

uint32_t read_unsigned(const unsigned char* p, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

bool is_index_type(int t) {
  return t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

const tinygltf::Accessor& get_accessor(const tinygltf::Model& model, int accessor, const std::string& file) {
  if (accessor < 0 || static_cast<std::size_t>(accessor) >= model.accessors.size())
    throw InputError(file, accessor_where(accessor), "cannot read mesh: accessor out of range");
  return model.accessors[accessor];
}

// glTF 2.0 §3.6.2.3: a sparse accessor overrides `count` elements at the given indices;
// `write(target, bytes)` stores one value of `value_size` bytes at element `target` < `size`.
template <class Write>
void apply_sparse(const tinygltf::Model& model, const tinygltf::Accessor& acc, std::size_t size, std::size_t value_size,
                  Write write, const std::string& where, const std::string& file) {
  const auto& sp = acc.sparse;
  if (sp.count < 0 || !is_index_type(sp.indices.componentType) || sp.indices.byteOffset < 0 || sp.values.byteOffset < 0)
    throw InputError(file, where + "/sparse", "cannot read mesh: invalid sparse accessor");
  const auto n = static_cast<std::size_t>(sp.count);
  const ElementSpan idx =
      checked_span(model, sp.indices.bufferView, sp.indices.byteOffset, n, component_size(sp.indices.componentType),
                   false, where + "/sparse/indices", file);
  const ElementSpan val = checked_span(model, sp.values.bufferView, sp.values.byteOffset, n, value_size, false,
                                       where + "/sparse/values", file);
  for (std::size_t i = 0; i < n; ++i) {
    const uint32_t target = read_unsigned(idx.data + i * idx.stride, sp.indices.componentType);
    if (target >= size) throw InputError(file, where + "/sparse/indices", "cannot read mesh: index out of range");
    write(target, val.data + i * val.stride);
  }
}

// One scalar of a custom attribute: normalized integers map to [0, 1] (glTF 2.0 §3.11).
float read_attribute_scalar(const unsigned char* p, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return static_cast<float>(*p) / 255.0f;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return static_cast<float>(v) / 65535.0f;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// Components of an accessor type (0 for an unknown one).
std::size_t type_components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

// The claims that decide what reading an accessor allocates. Its elements inside their views are
// checked as it is read, before anything is allocated for it: tinygltf has loaded the buffers by
// then, within mesh_bytes, so an unused accessor with a bad view costs nothing and stays unread.
void check_one_accessor(const tinygltf::Accessor& acc, const std::string& where, const std::string& file) {
  const std::size_t element =
      std::max<std::size_t>(component_size(acc.componentType), 1) * std::max<std::size_t>(type_components(acc.type), 1);
  const ResourceLimits& limits = resource_limits();
  if (acc.count > static_cast<std::size_t>(limits.mesh_bytes) / element)
    throw InputError(file, where,
                     "cannot read mesh: count " + std::to_string(acc.count) + " of " + std::to_string(element) +
                         "-byte elements, more than " + limit_text("mesh_bytes", limits.mesh_bytes));
  if (acc.bufferView < 0 && acc.count > static_cast<std::size_t>(limits.mesh_vertices))
    throw InputError(file, where,
                     "cannot read mesh: count " + std::to_string(acc.count) +
                         " without a bufferView (zeros that no file size bounds), more than " +
                         limit_text("mesh_vertices", limits.mesh_vertices));
  if (acc.sparse.isSparse && (acc.sparse.count < 1 || static_cast<std::size_t>(acc.sparse.count) > acc.count))
    throw InputError(file, where + "/sparse",
                     "cannot read mesh: sparse count " + std::to_string(acc.sparse.count) + "; expected 1 to count (" +
                         std::to_string(acc.count) + ")");
}

}  // namespace

void check_accessor_claims(const tinygltf::Model& model, const std::string& file) {
  for (std::size_t i = 0; i < model.accessors.size(); ++i)
    check_one_accessor(model.accessors[i], accessor_where(static_cast<int>(i)), file);
}

std::size_t accessor_count(const tinygltf::Model& model, int accessor) {
  if (accessor < 0 || static_cast<std::size_t>(accessor) >= model.accessors.size()) return 0;
  return model.accessors[accessor].count;
}

std::vector<glm::vec3> read_vec3_accessor(const tinygltf::Model& model, int accessor, const std::string& file) {
  const tinygltf::Accessor& acc = get_accessor(model, accessor, file);
  const std::string where = accessor_where(accessor);
  // Quantised attributes (KHR_mesh_quantization) are rejected with the extension; core glTF has float VEC3 only.
  if (acc.type != TINYGLTF_TYPE_VEC3 || acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw InputError(file, where, "cannot read mesh: expected a float VEC3 accessor");
  const ElementSpan span = acc.bufferView >= 0 ? accessor_span(model, acc, 3, true, where, file) : ElementSpan{};
  std::vector<glm::vec3> out(acc.count, glm::vec3(0.0f));
  for (std::size_t i = 0; i < span.count; ++i) std::memcpy(&out[i], span.data + i * span.stride, sizeof(glm::vec3));
  if (acc.sparse.isSparse)
    apply_sparse(
        model, acc, out.size(), sizeof(glm::vec3),
        [&](uint32_t t, const unsigned char* b) { std::memcpy(&out[t], b, sizeof(glm::vec3)); }, where, file);
  return out;
}

bool is_scalar_attribute_accessor(const tinygltf::Model& model, int accessor) {
  if (accessor < 0 || static_cast<std::size_t>(accessor) >= model.accessors.size())
    return true;  // diagnosed on reading
  const tinygltf::Accessor& acc = model.accessors[accessor];
  const int t = acc.componentType;
  return acc.type == TINYGLTF_TYPE_SCALAR &&
         (t == TINYGLTF_COMPONENT_TYPE_FLOAT || (acc.normalized && (t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                                                    t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)));
}

std::vector<float> read_scalar_accessor(const tinygltf::Model& model, int accessor, const std::string& file) {
  const tinygltf::Accessor& acc = get_accessor(model, accessor, file);
  const std::string where = accessor_where(accessor);
  if (!is_scalar_attribute_accessor(model, accessor))
    throw InputError(file, where,
                     "cannot read mesh: expected a float or normalized unsigned byte/short SCALAR accessor");
  const ElementSpan span = acc.bufferView >= 0 ? accessor_span(model, acc, 1, true, where, file) : ElementSpan{};
  std::vector<float> out(acc.count, 0.0f);
  for (std::size_t i = 0; i < span.count; ++i)
    out[i] = read_attribute_scalar(span.data + i * span.stride, acc.componentType);
  if (acc.sparse.isSparse)
    apply_sparse(
        model, acc, out.size(), component_size(acc.componentType),
        [&](uint32_t t, const unsigned char* b) { out[t] = read_attribute_scalar(b, acc.componentType); }, where, file);
  return out;
}

std::vector<uint32_t> read_index_accessor(const tinygltf::Model& model, int accessor, const std::string& file) {
  const tinygltf::Accessor& acc = get_accessor(model, accessor, file);
  const std::string where = accessor_where(accessor);
  if (acc.type != TINYGLTF_TYPE_SCALAR || !is_index_type(acc.componentType))
    throw InputError(file, where, "cannot read mesh: indices must be an unsigned byte, short or int SCALAR accessor");
  if (acc.bufferView < 0 || acc.sparse.isSparse)
    throw InputError(file, where, "cannot read mesh: index accessor without plain bufferView data");
  const ElementSpan span = accessor_span(model, acc, 1, false, where, file);
  std::vector<uint32_t> out(span.count);
  for (std::size_t i = 0; i < span.count; ++i) out[i] = read_unsigned(span.data + i * span.stride, acc.componentType);
  return out;
}

}  // namespace pv::mesh_detail
