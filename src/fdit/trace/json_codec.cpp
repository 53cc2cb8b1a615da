#include "fdit/trace/json_codec.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "fdit/common/json_parse.h"
#include "fdit/common/number_chars.h"
#include "fdit/trace/records/schema.h"

namespace fdit::trace {
namespace {

using Json = nlohmann::ordered_json;  // keeps the parameter list in its written order

// ---- encoding -------------------------------------------------------------------------------

// Length of the valid UTF-8 sequence starting at s[i], or 0 when it is not one.
std::size_t utf8Length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n;
  unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;  // no surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > s.size() || b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  }
  return n;
}

class JsonEmitter {
 public:
  JsonEmitter(std::string& out, bool charges) : out_(out), charges_(charges) {}

  void key(const char* name) {
    if (!first_) out_ += ',';
    first_ = false;
    out_ += '"';
    out_ += prefix_;
    out_ += name;
    out_ += "\":";
  }

  template <class T>
  void field(const char* name, const T& value) {
    key(name);
    put(value);
  }

  template <class T>
  void list(const char* name, const std::vector<T>& items) {
    key(name);
    out_ += '[';
    if constexpr (std::is_same_v<T, Charge>) {
      if (!charges_) {
        out_ += ']';
        return;
      }
    }
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i) out_ += ',';
      object(items[i]);
    }
    out_ += ']';
  }

  template <class T>
  void group(const char* prefix, const T& record) {
    const std::size_t keep = prefix_.size();
    prefix_ += prefix;
    describe(*this, record);
    prefix_.resize(keep);
  }

  template <class T>
  void object(const T& record) {
    out_ += '{';
    const bool outer_first = first_;
    std::string outer_prefix;
    outer_prefix.swap(prefix_);
    first_ = true;
    describe(*this, record);
    prefix_.swap(outer_prefix);
    first_ = outer_first;
    out_ += '}';
  }

  void put(const std::string& s) {
    out_ += '"';
    for (std::size_t i = 0; i < s.size();) {
      const unsigned char c = static_cast<unsigned char>(s[i]);
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += static_cast<char>(c);
      } else if (c == '\n') {
        out_ += "\\n";
      } else if (c == '\t') {
        out_ += "\\t";
      } else if (c == '\r') {
        out_ += "\\r";
      } else if (c < 0x20 || c == 0x7F) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out_ += buf;
      } else if (c >= 0x80) {
        const std::size_t n = utf8Length(s, i);
        if (n == 0) {
          out_ += "\\ufffd";  // a byte that is not UTF-8: JSON cannot carry it
          ++i;
          continue;
        }
        out_.append(s, i, n);
        i += n;
        continue;
      } else {
        out_ += static_cast<char>(c);
      }
      ++i;
    }
    out_ += '"';
  }
  void put(const char* s) { put(std::string(s)); }
  void put(bool b) { out_ += b ? "true" : "false"; }
  void put(std::uint32_t v) { integer(v); }
  void put(std::uint64_t v) { integer(v); }
  void put(int v) { integer(v); }
  void put(std::int8_t v) { integer(static_cast<int>(v)); }
  void put(TreeEvent::Kind k) { put(kindName(k)); }
  void put(double x) {
    if (std::isnan(x)) {
      out_ += "\"NaN\"";
    } else if (std::isinf(x)) {
      out_ += x > 0 ? "\"Infinity\"" : "\"-Infinity\"";
    } else if (x == 0 && std::signbit(x)) {
      out_ += "-0.0";  // "-0" would read back as the integer 0
    } else {
      char buf[32];
      out_.append(buf, shortestChars(buf, buf + sizeof buf, x));
    }
  }
  template <class T>
  void put(const std::vector<T>& values) {
    out_ += '[';
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i) out_ += ',';
      put(values[i]);
    }
    out_ += ']';
  }
  void put(const std::vector<std::pair<std::string, std::string>>& params) {
    out_ += '{';
    for (std::size_t i = 0; i < params.size(); ++i) {
      if (i) out_ += ',';
      put(params[i].first);
      out_ += ':';
      put(params[i].second);
    }
    out_ += '}';
  }

 private:
  template <class I>
  void integer(I v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, r.ptr);
  }

  std::string& out_;
  bool charges_;
  bool first_ = true;
  std::string prefix_;
};

template <class E>
void appendEvent(std::string& out, std::uint64_t seq, const E& e, const EncodeOptions& o) {
  JsonEmitter j(out, o.charges);
  out += '{';
  j.field("type", typeName(eventTypeOf<E>()));
  j.field("seq", seq);
  describe(j, e);
  out += "}\n";
}

// ---- decoding -------------------------------------------------------------------------------

std::string describeJson(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::array:
      return "a list";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::number_float:
      return "a non-integer number";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
      return "an integer";
    default:
      return "an unknown value";
  }
}

// Where in a record a field sits ("steps[2].charges[5]."), kept as a chain of list positions
// and spelled out only when something is wrong.
struct Where {
  const Where* parent = nullptr;
  const char* list = nullptr;
  std::size_t index = 0;

  std::string str() const {
    if (!list) return "";
    return (parent ? parent->str() : "") + list + "[" + std::to_string(index) + "].";
  }
};

// Collects the names describe() asks for, to name a field that is not one of them.
struct NameCollector {
  std::vector<std::string> names;
  std::string prefix;
  template <class T>
  void field(const char* name, const T&) {
    names.push_back(prefix + name);
  }
  template <class T>
  void list(const char* name, const std::vector<T>&) {
    names.push_back(prefix + name);
  }
  template <class T>
  void group(const char* p, const T& record) {
    const std::size_t keep = prefix.size();
    prefix += p;
    describe(*this, record);
    prefix.resize(keep);
  }
};

// Reads the fields schema.h lists from one JSON object, insisting on each one and on no others.
class JsonFieldReader {
 public:
  JsonFieldReader(const Json& object, const Where& where) : obj_(object), where_(where) {}

  template <class T>
  void field(const char* name, T& value) {
    const Json& j = need(name);
    try {
      get(j, value);
    } catch (const DecodeError& e) {
      fail("field '" + qualified(name) + "': " + e.what());
    }
  }

  template <class T>
  void list(const char* name, std::vector<T>& items) {
    const Json& j = need(name);
    if (!j.is_array()) {
      fail("field '" + qualified(name) + "': expected a list, got " + describeJson(j));
    }
    items.clear();
    items.resize(j.size());
    for (std::size_t i = 0; i < j.size(); ++i) {
      const Where inner{&where_, name, i};
      if (!j[i].is_object()) {
        const std::string at = inner.str();
        fail("field '" + at.substr(0, at.size() - 1) + "': expected an object, got " +
             describeJson(j[i]));
      }
      JsonFieldReader r(j[i], inner);
      describe(r, items[i]);
      r.finish(items[i], {});
    }
  }

  template <class T>
  void group(const char* prefix, T& record) {
    const std::size_t keep = prefix_.size();
    prefix_ += prefix;
    describe(*this, record);
    prefix_.resize(keep);
  }

  // The field `name`, counted as read.
  const Json& need(const char* name) {
    const auto it = obj_.find(prefix_.empty() ? std::string(name) : prefix_ + name);
    if (it == obj_.end()) fail("missing field '" + qualified(name) + "'");
    ++used_;
    return *it;
  }

  // After describe(*this, record): any field left over is an error naming it. `extra` lists
  // fields read outside describe() (type, seq).
  template <class T>
  void finish(const T& record, std::initializer_list<const char*> extra) const {
    if (used_ == obj_.size()) return;
    NameCollector known;
    for (const char* e : extra) known.names.emplace_back(e);
    describe(known, record);
    for (auto it = obj_.begin(); it != obj_.end(); ++it) {
      bool found = false;
      for (const auto& k : known.names) found = found || k == it.key();
      if (!found) fail("unknown field '" + where_.str() + it.key() + "'");
    }
    fail("a field given twice in " + (where_.list ? where_.str() : std::string("the record")));
  }

  [[noreturn]] void fail(const std::string& what) const { throw DecodeError(what); }
  // "steps[2].charges[5].force", "steps[0].ellipsoid_v": how the field is named in messages.
  std::string qualified(const char* name) const { return where_.str() + prefix_ + name; }

 private:
  static void get(const Json& j, std::string& s) {
    if (!j.is_string()) throw DecodeError("expected a string, got " + describeJson(j));
    s = j.get_ref<const std::string&>();
  }
  static void get(const Json& j, bool& b) {
    if (!j.is_boolean()) throw DecodeError("expected true or false, got " + describeJson(j));
    b = j.get<bool>();
  }
  static std::string shown(const Json& j) {
    return j.is_number() || j.is_string() ? j.dump() : describeJson(j);
  }
  static std::uint64_t unsignedValue(const Json& j, std::uint64_t max) {
    if (!j.is_number_unsigned() || j.get<std::uint64_t>() > max) {
      throw DecodeError("expected an integer from 0 to " + std::to_string(max) + ", got " +
                        shown(j));
    }
    return j.get<std::uint64_t>();
  }
  static std::int64_t signedValue(const Json& j, std::int64_t lo, std::int64_t hi) {
    bool ok = false;
    if (j.is_number_unsigned()) {
      ok = j.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi);
    } else if (j.is_number_integer()) {
      ok = j.get<std::int64_t>() >= lo && j.get<std::int64_t>() <= hi;
    }
    if (!ok) {
      throw DecodeError("expected an integer from " + std::to_string(lo) + " to " +
                        std::to_string(hi) + ", got " + shown(j));
    }
    return j.get<std::int64_t>();
  }
  static void get(const Json& j, std::uint32_t& v) {
    v = static_cast<std::uint32_t>(unsignedValue(j, std::numeric_limits<std::uint32_t>::max()));
  }
  static void get(const Json& j, std::uint64_t& v) {
    v = unsignedValue(j, std::numeric_limits<std::uint64_t>::max());
  }
  static void get(const Json& j, int& v) {
    v = static_cast<int>(
        signedValue(j, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
  }
  static void get(const Json& j, std::int8_t& v) {
    v = static_cast<std::int8_t>(signedValue(j, -128, 127));
  }
  static void get(const Json& j, double& x) {
    if (j.is_number()) {
      x = j.get<double>();
      return;
    }
    if (j.is_string()) {
      const auto& s = j.get_ref<const std::string&>();
      if (s == "Infinity") return void(x = std::numeric_limits<double>::infinity());
      if (s == "-Infinity") return void(x = -std::numeric_limits<double>::infinity());
      if (s == "NaN") return void(x = std::numeric_limits<double>::quiet_NaN());
    }
    throw DecodeError("expected a number (or \"Infinity\", \"-Infinity\", \"NaN\"), got " +
                      shown(j));
  }
  static void get(const Json& j, TreeEvent::Kind& k) {
    if (j.is_string()) {
      for (auto c : {TreeEvent::Kind::kAdd, TreeEvent::Kind::kRewire, TreeEvent::Kind::kPrune,
                     TreeEvent::Kind::kInvalidEdge}) {
        if (j.get_ref<const std::string&>() == kindName(c)) return void(k = c);
      }
    }
    throw DecodeError("expected one of \"add\", \"rewire\", \"prune\", \"invalid_edge\", got " +
                      shown(j));
  }
  template <class T>
  static void get(const Json& j, std::vector<T>& values) {
    if (!j.is_array()) throw DecodeError("expected a list, got " + describeJson(j));
    values.resize(j.size());
    for (std::size_t i = 0; i < j.size(); ++i) {
      try {
        get(j[i], values[i]);
      } catch (const DecodeError& e) {
        throw DecodeError("item " + std::to_string(i) + ": " + e.what());
      }
    }
  }
  static void get(const Json& j, std::vector<std::pair<std::string, std::string>>& params) {
    if (!j.is_object()) throw DecodeError("expected an object, got " + describeJson(j));
    params.clear();
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!it->is_string()) {
        throw DecodeError("parameter '" + it.key() + "': expected a string, got " +
                          describeJson(*it));
      }
      params.emplace_back(it.key(), it->get<std::string>());
    }
  }

  const Json& obj_;
  const Where& where_;
  std::string prefix_;
  std::size_t used_ = 0;
};

Json parseObject(std::string_view line) {
  Json j;
  try {
    j = parseOrderedJsonText(line);
  } catch (const JsonTextError& e) {
    throw DecodeError(e.what());
  }
  if (!j.is_object()) throw DecodeError("expected a JSON object, got " + describeJson(j));
  return j;
}

EventType typeFromName(const std::string& name) {
  for (int t = 0; t < kEventTypeCount; ++t) {
    if (name == typeName(static_cast<EventType>(t))) return static_cast<EventType>(t);
  }
  throw DecodeError("unknown record type '" + name +
                    "'; expected header, batch, query, tree, solution or end");
}

EventType readType(JsonFieldReader& r) {
  std::string name;
  r.field("type", name);
  return typeFromName(name);
}

}  // namespace

void appendJson(std::string& out, const Header& header) {
  JsonEmitter j(out, true);
  out += '{';
  j.field("type", typeName(EventType::kHeader));
  describe(j, header);
  out += "}\n";
}

void appendJson(std::string& out, std::uint64_t seq, const BatchEvent& e, const EncodeOptions& o) {
  appendEvent(out, seq, e, o);
}
void appendJson(std::string& out, std::uint64_t seq, const QueryEvent& e, const EncodeOptions& o) {
  appendEvent(out, seq, e, o);
}
void appendJson(std::string& out, std::uint64_t seq, const TreeEvent& e, const EncodeOptions& o) {
  appendEvent(out, seq, e, o);
}
void appendJson(std::string& out, std::uint64_t seq, const SolutionEvent& e,
                const EncodeOptions& o) {
  appendEvent(out, seq, e, o);
}
void appendJson(std::string& out, std::uint64_t seq, const EndEvent& e, const EncodeOptions& o) {
  appendEvent(out, seq, e, o);
}
void appendJson(std::string& out, const Record& r, const EncodeOptions& o) {
  std::visit([&](const auto& e) { appendEvent(out, r.seq, e, o); }, r.event);
}

std::string stepJson(const QueryEvent& q, std::uint64_t seq, std::size_t step_index) {
  std::string out;
  JsonEmitter j(out, true);
  out += '{';
  j.field("type", "step");
  j.field("seq", seq);
  j.field("iteration", q.iteration);
  j.field("batch", q.batch);
  j.field("query", q.query);
  j.field("vertex", q.vertex);
  j.field("k", q.k);
  describe(j, q.steps.at(step_index));
  out += '}';
  return out;
}

Header decodeJsonHeader(std::string_view line) {
  const Json j = parseObject(line);
  const Where top;
  JsonFieldReader r(j, top);
  const auto type = j.find("type");
  if (type == j.end() || !type->is_string() || *type != "header") {
    throw DecodeError("the first record is not a fdit trace header (no \"type\":\"header\")");
  }
  const auto schema = j.find("schema");
  if (schema == j.end() || !schema->is_string()) {
    throw SchemaError("the header names no schema; expected \"schema\":\"" + std::string(kSchema) +
                      "\"");
  }
  if (*schema != kSchema) {
    throw SchemaError("schema '" + schema->get<std::string>() +
                      "' is not supported; this build reads '" + kSchema + "'");
  }
  Header h;
  r.need("type");
  describe(r, h);
  r.finish(h, {"type"});
  return h;
}

void decodeJson(std::string_view line, Record& out) {
  const Json j = parseObject(line);
  const Where top;
  JsonFieldReader r(j, top);
  const EventType type = readType(r);
  r.field("seq", out.seq);
  const bool event = emplaceEventOfType(type, out.event, [&r](auto& e) {
    describe(r, e);
    r.finish(e, {"type", "seq"});
  });
  if (!event) throw DecodeError("a second header record");
}

namespace {

// Consumes `literal` at s[pos]; false (pos unchanged) when it is not there.
bool eat(std::string_view s, std::size_t& pos, std::string_view literal) {
  if (s.substr(pos, literal.size()) != literal) return false;
  pos += literal.size();
  return true;
}

template <class I>
bool eatNumber(std::string_view s, std::size_t& pos, I& value) {
  const auto r = std::from_chars(s.data() + pos, s.data() + s.size(), value);
  if (r.ec != std::errc() || r.ptr == s.data() + pos) return false;
  pos = static_cast<std::size_t>(r.ptr - s.data());
  return true;
}

}  // namespace

RecordKey peekJson(std::string_view line) {
  RecordKey k;
  std::size_t p = 0;
  bool ok = eat(line, p, "{\"type\":\"");
  if (ok) {
    const std::size_t end = line.find('"', p);
    ok = end != std::string_view::npos;
    if (ok) {
      const std::string name(line.substr(p, end - p));
      p = end + 1;
      int t = 1;
      while (t < kEventTypeCount && name != typeName(static_cast<EventType>(t))) ++t;
      ok = t < kEventTypeCount;
      if (ok) k.type = static_cast<EventType>(t);
    }
  }
  ok = ok && eat(line, p, ",\"seq\":") && eatNumber(line, p, k.seq) &&
       eat(line, p, ",\"iteration\":") && eatNumber(line, p, k.iteration) &&
       eat(line, p, ",\"batch\":") && eatNumber(line, p, k.batch);
  if (ok && k.type == EventType::kQuery) {
    ok = eat(line, p, ",\"query\":") && eatNumber(line, p, k.query);
  }
  ok = ok && p < line.size() && (line[p] == ',' || line[p] == '}');
  if (ok) return k;
  // Not this writer's layout (hand-edited, another tool): decode it properly.
  Record r;
  decodeJson(line, r);
  k.type = typeOf(r.event);
  k.seq = r.seq;
  std::visit(
      [&](const auto& e) {
        k.iteration = e.iteration;
        k.batch = e.batch;
      },
      r.event);
  if (const auto* q = std::get_if<QueryEvent>(&r.event)) k.query = q->query;
  return k;
}

}  // namespace fdit::trace
