#include "arflow/npy.h"

#include <cctype>
#include <cstring>
#include <limits>

#include "arflow/errors.h"
#include "files.h"

namespace arflow {

namespace {

const char kMagic[] = "\x93NUMPY";
constexpr size_t kMagicLen = 6;
constexpr size_t kAlign = 64;         // numpy's ARRAY_ALIGN
constexpr size_t kGrowthDigits = 21;  // numpy's GROWTH_AXIS_MAX_DIGITS

struct DtypeInfo {
  char kind;  // 'f', 'i', 'u', 'b'
  int size;
  torch::ScalarType type;
};

const DtypeInfo kDtypes[] = {
    {'f', 2, torch::kFloat16}, {'f', 4, torch::kFloat32}, {'f', 8, torch::kFloat64},
    {'i', 1, torch::kInt8},    {'i', 2, torch::kInt16},   {'i', 4, torch::kInt32},
    {'i', 8, torch::kInt64},   {'u', 1, torch::kUInt8},   {'b', 1, torch::kBool},
};

const DtypeInfo* find_dtype(char kind, int size) {
  for (const auto& d : kDtypes)
    if (d.kind == kind && d.size == size) return &d;
  return nullptr;
}

const DtypeInfo* find_dtype(torch::ScalarType type) {
  for (const auto& d : kDtypes)
    if (d.type == type) return &d;
  return nullptr;
}

struct Header {
  std::string descr;
  bool fortran_order = false;
  std::vector<int64_t> shape;
  size_t data_offset = 0;
};

// The text after `'key':` in a header's dict (spaces skipped), or "" when the key is absent.
// Scanned by hand, not with std::regex: libstdc++'s regex recurses once per character matched, so
// a long header (v2 allows 4 GB) overflowed the stack.
std::string dict_value(const std::string& text, const std::string& key) {
  const std::string quoted = "'" + key + "'";
  const size_t at = text.find(quoted);
  if (at == std::string::npos) return "";
  size_t i = at + quoted.size();
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (i >= text.size() || text[i] != ':') return "";
  ++i;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  return text.substr(i);
}

// numpy writes "", "5," or "5, 56, 6" (Python 2 numpy "5L, 6L") inside the shape's parentheses:
// whole numbers separated by commas, one trailing comma allowed.
std::vector<int64_t> shape_dims(const std::string& dims, const std::string& where) {
  auto malformed = [&] {
    fail(where, "malformed .npy header (shape is not a tuple of whole numbers): (" + dims.substr(0, 200) + ")");
  };
  std::vector<int64_t> shape;
  size_t i = 0;
  auto skip_space = [&] {
    while (i < dims.size() && std::isspace(static_cast<unsigned char>(dims[i]))) ++i;
  };
  skip_space();
  while (i < dims.size()) {
    const size_t from = i;
    while (i < dims.size() && std::isdigit(static_cast<unsigned char>(dims[i]))) ++i;
    const std::string digits = dims.substr(from, i - from);
    if (digits.empty()) malformed();
    if (digits.size() > 18)
      fail(where, "shape dimension " + digits.substr(0, 24) + (digits.size() > 24 ? "..." : "") + " is too large");
    shape.push_back(std::stoll(digits));  // < 10^18: fits int64
    if (shape.size() > 64) fail(where, "the shape has more than 64 dimensions (numpy's most)");
    if (i < dims.size() && dims[i] == 'L') ++i;
    skip_space();
    if (i < dims.size()) {
      if (dims[i] != ',') malformed();
      ++i;
      skip_space();
    }
  }
  return shape;
}

Header parse_header(const std::string& bytes, const std::string& where) {
  if (bytes.size() < kMagicLen + 4 || bytes.compare(0, kMagicLen, kMagic, kMagicLen) != 0)
    fail(where, "not a .npy file (no NUMPY magic)");
  const int major = static_cast<unsigned char>(bytes[6]);
  size_t header_len, prefix;
  if (major == 1) {
    header_len = static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
    prefix = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) fail(where, "truncated .npy header");
    header_len = 0;
    for (int i = 3; i >= 0; --i) header_len = (header_len << 8) | static_cast<unsigned char>(bytes[8 + i]);
    prefix = 12;
  } else {
    fail(where, "unsupported .npy format version " + std::to_string(major));
  }
  if (bytes.size() < prefix + header_len) fail(where, "truncated .npy header");
  const std::string text = bytes.substr(prefix, header_len);
  Header h;
  h.data_offset = prefix + header_len;
  const std::string descr = dict_value(text, "descr"), order = dict_value(text, "fortran_order"),
                    shape = dict_value(text, "shape");
  if (descr.size() < 2 || descr[0] != '\'' || descr.find('\'', 1) == std::string::npos)
    fail(where, "malformed .npy header (no descr): " + text.substr(0, 200));
  h.descr = descr.substr(1, descr.find('\'', 1) - 1);
  if (order.compare(0, 4, "True") != 0 && order.compare(0, 5, "False") != 0)
    fail(where, "malformed .npy header (no fortran_order)");
  h.fortran_order = order.compare(0, 4, "True") == 0;
  if (shape.empty() || shape[0] != '(' || shape.find(')') == std::string::npos)
    fail(where, "malformed .npy header (no shape)");
  const std::string dims = shape.substr(1, shape.find(')') - 1);
  h.shape = shape_dims(dims, where);
  return h;
}

void byteswap(char* data, size_t count, int size) {
  for (size_t i = 0; i < count; ++i) std::reverse(data + i * size, data + (i + 1) * size);
}

}  // namespace

torch::Tensor parse_npy(const std::string& bytes, const std::string& where) {
  Header h = parse_header(bytes, where);
  if (h.descr.size() < 3 || h.descr.find_first_not_of("0123456789", 2) != std::string::npos)
    fail(where, "unsupported dtype '" + h.descr.substr(0, 40) + (h.descr.size() > 40 ? "...'" : "'"));
  const char order = h.descr[0];
  const char kind = h.descr[1];
  const int size = std::atoi(h.descr.c_str() + 2);
  const DtypeInfo* dtype = find_dtype(kind, size);
  if (kind == 'O') fail(where, "holds pickled Python objects (dtype 'O'), which cannot be read");
  if (dtype == nullptr || (order != '<' && order != '>' && order != '|' && order != '='))
    fail(where, "unsupported dtype '" + h.descr + "'");
  // Elements, checked for overflow: a hostile shape must not wrap around. The product of the
  // nonzero dimensions is checked too, since strides are made of it even when a 0 makes the count 0
  // (found by fuzz_npy: (68, 0, 56, 6, 8100000000800, 56, 6) overflowed LibTorch's strides).
  int64_t count = 1, strides = 1;
  for (int64_t d : h.shape) {
    if (d < 0) fail(where, "negative dimension in shape " + c10::str(h.shape));
    if (d > 0 && strides > std::numeric_limits<int64_t>::max() / 8 / d)
      fail(where, "shape " + c10::str(h.shape) + " is too large");
    count *= d;
    strides *= std::max<int64_t>(d, 1);
  }
  const size_t nbytes = static_cast<size_t>(count) * size;
  const size_t available = bytes.size() - h.data_offset;
  if (available < nbytes)
    fail(where, "truncated: shape " + c10::str(h.shape) + " needs " + std::to_string(nbytes) +
                    " bytes of data, the file has " + std::to_string(available));
  // Fortran order: the bytes are the C-order array of the reversed shape, transposed.
  std::vector<int64_t> stored_shape = h.shape;
  if (h.fortran_order) std::reverse(stored_shape.begin(), stored_shape.end());
  auto tensor = torch::empty(stored_shape, torch::TensorOptions().dtype(dtype->type));
  if (nbytes > 0)
    std::memcpy(tensor.data_ptr(), bytes.data() + h.data_offset, nbytes);  // an empty tensor has no data pointer
  if (order == '>' && size > 1) byteswap(static_cast<char*>(tensor.data_ptr()), count, size);
  if (h.fortran_order) {
    std::vector<int64_t> perm(h.shape.size());
    for (size_t i = 0; i < perm.size(); ++i) perm[i] = static_cast<int64_t>(perm.size() - 1 - i);
    tensor = tensor.permute(perm).contiguous();
  }
  return tensor;
}

std::string serialize_npy(const torch::Tensor& tensor_in) {
  const DtypeInfo* dtype = find_dtype(tensor_in.scalar_type());
  if (dtype == nullptr) fail("write_npy", std::string("unsupported dtype ") + c10::toString(tensor_in.scalar_type()));
  auto tensor = tensor_in.detach().to(torch::kCPU).contiguous();
  std::string descr = std::string(dtype->size == 1 ? "|" : "<") + dtype->kind + std::to_string(dtype->size);
  std::string shape = "(";
  for (int64_t i = 0; i < tensor.dim(); ++i)
    shape += std::to_string(tensor.size(i)) + (tensor.dim() == 1 ? "," : (i + 1 < tensor.dim() ? ", " : ""));
  shape += ")";
  std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': " + shape + ", }";
  if (tensor.dim() > 0) header += std::string(kGrowthDigits - std::to_string(tensor.size(0)).size(), ' ');
  const size_t hlen = header.size() + 1;
  const size_t padlen = kAlign - ((kMagicLen + 4 + hlen) % kAlign);
  const size_t total_header = hlen + padlen;
  if (total_header > 65535) fail("write_npy", "array header too long");
  std::string out(kMagic, kMagicLen);
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(total_header & 0xff);
  out += static_cast<char>((total_header >> 8) & 0xff);
  out += header + std::string(padlen, ' ') + "\n";
  out.append(static_cast<const char*>(tensor.data_ptr()), tensor.numel() * dtype->size);
  return out;
}

torch::Tensor read_npy(const std::string& path) { return parse_npy(read_file_bytes(path), path); }

void write_npy(const std::string& path, const torch::Tensor& tensor) { write_file_atomic(path, serialize_npy(tensor)); }

}  // namespace arflow
