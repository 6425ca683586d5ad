// CdrDecoder: a decoding plan built once from the type's DynamicType, then plain CDR (XCDR1, the
// encoding of Fast DDS 2.9's final types) read straight from the bytes into JSON. Deserializing
// into DynamicData and walking it, as DynamicReader does, costs two orders of magnitude more.
#include <fastrtps/types/DynamicTypeMember.h>

#include <algorithm>
#include <cstring>
#include <map>

#include "swarm/dds/dynamic.hpp"
#include "swarm/dds/raw_reader.hpp"

namespace swarm::dds {
namespace {
namespace t = eprosima::fastrtps::types;
}

struct CdrDecoder::Plan {
  enum class Kind {
    kBool,
    kByte,
    kChar,
    kI16,
    kU16,
    kI32,
    kU32,
    kI64,
    kU64,
    kF32,
    kF64,
    kString,
    kEnum,
    kStruct,
    kSequence,
    kArray
  };
  Kind kind = Kind::kBool;
  std::vector<std::pair<std::string, Plan>> members;  // Struct, in declaration order
  std::vector<Plan> element;                          // Sequence, Array: one element plan
  std::uint32_t length = 0;                           // Array: element count
  std::map<std::uint32_t, std::string> enum_names;    // Enum: value -> IDL name
};

namespace {

using Plan = CdrDecoder::Plan;
using Kind = Plan::Kind;

t::DynamicType_ptr resolved(t::DynamicType_ptr type) {
  while (type && type->get_kind() == t::TK_ALIAS) type = type->get_descriptor()->get_base_type();
  return type;
}

std::vector<t::DynamicTypeMember*> members_in_order(const t::DynamicType_ptr& type) {
  std::map<t::MemberId, t::DynamicTypeMember*> by_id;
  type->get_all_members(by_id);
  std::vector<t::DynamicTypeMember*> out;
  for (const auto& [id, member] : by_id) out.push_back(member);
  std::sort(out.begin(), out.end(), [](auto* a, auto* b) {
    return a->get_descriptor()->get_index() < b->get_descriptor()->get_index();
  });
  return out;
}

Plan build_plan(t::DynamicType_ptr type, const std::string& where) {
  type = resolved(type);
  Plan p;
  switch (type->get_kind()) {
    case t::TK_BOOLEAN:
      p.kind = Kind::kBool;
      break;
    case t::TK_BYTE:
      p.kind = Kind::kByte;
      break;
    case t::TK_CHAR8:
      p.kind = Kind::kChar;
      break;
    case t::TK_INT16:
      p.kind = Kind::kI16;
      break;
    case t::TK_UINT16:
      p.kind = Kind::kU16;
      break;
    case t::TK_INT32:
      p.kind = Kind::kI32;
      break;
    case t::TK_UINT32:
      p.kind = Kind::kU32;
      break;
    case t::TK_INT64:
      p.kind = Kind::kI64;
      break;
    case t::TK_UINT64:
      p.kind = Kind::kU64;
      break;
    case t::TK_FLOAT32:
      p.kind = Kind::kF32;
      break;
    case t::TK_FLOAT64:
      p.kind = Kind::kF64;
      break;
    case t::TK_STRING8:
      p.kind = Kind::kString;
      break;
    case t::TK_ENUM: {
      p.kind = Kind::kEnum;
      std::map<t::MemberId, t::DynamicTypeMember*> literals;
      type->get_all_members(literals);  // an enum's member ids are its values
      for (const auto& [value, literal] : literals) p.enum_names[value] = literal->get_name();
      break;
    }
    case t::TK_STRUCTURE:
      p.kind = Kind::kStruct;
      for (auto* m : members_in_order(type)) {
        p.members.emplace_back(m->get_name(), build_plan(m->get_descriptor()->get_type(),
                                                         where + "." + m->get_name()));
      }
      break;
    case t::TK_SEQUENCE:
    case t::TK_ARRAY:
      p.kind = type->get_kind() == t::TK_SEQUENCE ? Kind::kSequence : Kind::kArray;
      p.length = type->get_descriptor()->get_total_bounds();
      p.element.push_back(build_plan(type->get_descriptor()->get_element_type(), where + "[]"));
      break;
    default:
      throw DdsError(where + ": type kind " + std::to_string(type->get_kind()) +
                     " is not decoded from CDR");
  }
  return p;
}

/// Thrown inside the decoder; turned into a DdsError naming the topic.
struct Malformed {
  const char* why;
};

class CdrCursor {
 public:
  CdrCursor(const std::uint8_t* data, std::size_t size, bool little_endian)
      : data_(data), size_(size), swap_(little_endian != host_little_endian()) {}

  template <typename T>
  T read() {
    align(sizeof(T));
    need(sizeof(T));
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, data_ + pos_, sizeof(T));
    if (swap_) std::reverse(raw, raw + sizeof(T));
    pos_ += sizeof(T);
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }
  std::string read_string() {
    const auto length = read<std::uint32_t>();  // includes the terminating NUL
    if (length == 0) return {};
    need(length);
    const char* text = reinterpret_cast<const char*>(data_ + pos_);
    pos_ += length;
    return std::string(text, strnlen(text, length));
  }
  std::size_t remaining() const { return size_ - pos_; }

 private:
  static bool host_little_endian() {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }
  void align(std::size_t n) { pos_ = (pos_ + n - 1) / n * n; }  // relative to the body's start
  void need(std::size_t n) const {
    if (pos_ > size_ || size_ - pos_ < n) throw Malformed{"truncated"};
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool swap_;
};

nlohmann::json decode(const Plan& p, CdrCursor& in);

nlohmann::json decode_items(const Plan& element, std::uint32_t count, CdrCursor& in) {
  if (count > in.remaining() && element.kind != Kind::kStruct) throw Malformed{"bad length"};
  nlohmann::json items = nlohmann::json::array();
  for (std::uint32_t i = 0; i < count; ++i) items.push_back(decode(element, in));
  return items;
}

nlohmann::json decode(const Plan& p, CdrCursor& in) {
  switch (p.kind) {
    case Kind::kBool:
      return in.read<std::uint8_t>() != 0;
    case Kind::kByte:
      return in.read<std::uint8_t>();
    case Kind::kChar:
      return std::string(1, static_cast<char>(in.read<std::uint8_t>()));
    case Kind::kI16:
      return in.read<std::int16_t>();
    case Kind::kU16:
      return in.read<std::uint16_t>();
    case Kind::kI32:
      return in.read<std::int32_t>();
    case Kind::kU32:
      return in.read<std::uint32_t>();
    case Kind::kI64:
      return in.read<std::int64_t>();
    case Kind::kU64:
      return in.read<std::uint64_t>();
    case Kind::kF32:
      return in.read<float>();
    case Kind::kF64:
      return in.read<double>();
    case Kind::kString:
      return in.read_string();
    case Kind::kEnum: {
      const auto it = p.enum_names.find(in.read<std::uint32_t>());
      if (it == p.enum_names.end()) throw Malformed{"enum value out of range"};
      return it->second;
    }
    case Kind::kStruct: {
      nlohmann::json j = nlohmann::json::object();
      for (const auto& [name, member] : p.members) j[name] = decode(member, in);
      return j;
    }
    case Kind::kSequence: {
      const auto count = in.read<std::uint32_t>();
      if (p.length != 0 && count > p.length) throw Malformed{"sequence longer than its bound"};
      return decode_items(p.element.front(), count, in);
    }
    case Kind::kArray:
      return decode_items(p.element.front(), p.length, in);
  }
  throw Malformed{"unknown kind"};
}

}  // namespace

CdrDecoder::CdrDecoder(const TopicSpec& spec) : spec_(&spec) {
  auto type = dynamic_type_for(spec.type_name);
  if (!type) throw DdsError(std::string("no TypeObject for ") + spec.type_name);
  plan_ = std::make_unique<Plan>(build_plan(type, spec.name));
}

CdrDecoder::~CdrDecoder() = default;
CdrDecoder::CdrDecoder(CdrDecoder&&) noexcept = default;
CdrDecoder& CdrDecoder::operator=(CdrDecoder&&) noexcept = default;

const TopicSpec& CdrDecoder::spec() const { return *spec_; }

nlohmann::json CdrDecoder::to_json(const std::vector<std::uint8_t>& cdr) {
  // Encapsulation header: 0x00 0x00 plain CDR big endian, 0x00 0x01 little endian; 2 option bytes.
  if (cdr.size() < 4 || cdr[0] != 0 || cdr[1] > 1) {
    throw DdsError(std::string(spec_->name) +
                   ": sample is not plain CDR (bad encapsulation header)");
  }
  CdrCursor in(cdr.data() + 4, cdr.size() - 4, cdr[1] == 1);
  try {
    return decode(*plan_, in);
  } catch (const Malformed& m) {
    throw DdsError(std::string(spec_->name) + ": sample does not decode (" + m.why + ")");
  }
}

}  // namespace swarm::dds
