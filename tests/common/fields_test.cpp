#include "evogait/common/fields_idl.h"
#include "evogait/common/fields_json.h"

#include <gtest/gtest.h>

#include "evogait/common/error.h"

namespace demo {

enum class Shape { kRound, kSquare };
inline constexpr evogait::fields::Choices<Shape, 2> kShapes{{{Shape::kRound, "round"}, {Shape::kSquare, "square"}}};

struct Inner {
  double y = 1.5;
  std::vector<double> ys = {0.1};
  bool operator==(const Inner&) const = default;
};

struct Pair {
  int a = 0;
  int b = 0;
  bool operator==(const Pair&) const = default;
};

// A hand-written JSON form: "a:b".
struct PairCodec {
  static void Read(const nlohmann::json& j, const std::string& path, Pair& p) {
    if (!j.is_string()) evogait::ThrowInvalid(path + ": expected \"a:b\"");
    const auto s = j.get<std::string>();
    const auto colon = s.find(':');
    p.a = std::stoi(s.substr(0, colon));
    p.b = std::stoi(s.substr(colon + 1));
  }
  static nlohmann::json Write(const Pair& p) { return std::to_string(p.a) + ":" + std::to_string(p.b); }
  static nlohmann::json Schema(const Pair& p) { return {{"type", "string"}, {"default", Write(p)}}; }
};

struct Outer {
  double x = 2.0;
  int n = 3;
  std::uint64_t seed = 0;
  bool on = true;
  std::string name = "demo";
  Shape shape = Shape::kRound;
  double radius_m = 0.5;  // only for round shapes
  std::vector<Shape> shapes;
  Inner inner;
  Pair pair;
  bool operator==(const Outer&) const = default;
};

template <class V>
void Fields(V& v, Inner& o) {
  v.Number("y", o.y, evogait::fields::Between(0, 10), "A number.");
  v.NumberList("ys", o.ys, evogait::fields::List{evogait::fields::Between(0, 1), 1}, "Numbers.");
}

template <class V>
void Fields(V& v, Outer& o) {
  using evogait::fields::Between;
  v.Number("x", o.x, Between(0, 10), "The x.");
  v.Integer("n", o.n, Between(1, 5), "The n.");
  v.Unsigned("seed", o.seed, "The seed.");
  v.Bool("on", o.on, "On.");
  v.Text("name", o.name, Between(1, 8), "The name.");
  v.Enum("shape", o.shape, kShapes, "The shape.");
  if (v.Only(o.shape == Shape::kRound, "radius_m", "the shape is \"round\""))
    v.Number("radius_m", o.radius_m, evogait::fields::Above(0), "The radius.");
  v.EnumList("shapes", o.shapes, kShapes, "More shapes.");
  v.Object("inner", o.inner, "The inner part.");
  v.Value("pair", o.pair, PairCodec{}, "A pair.");
}

}  // namespace demo

namespace {

using evogait::Error;
using demo::Outer;
namespace fields = evogait::fields;

Outer ReadOuter(const std::string& text) {
  Outer o;
  fields::Read(nlohmann::json::parse(text), "top", o);
  return o;
}

std::string ErrorOf(const std::string& text) {
  try {
    ReadOuter(text);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), evogait::ErrorCode::kInvalidArgument);
    return e.what();
  }
  return "";
}

TEST(Fields, ReadsEveryDeclaredKindAndKeepsWhatIsAbsent) {
  const Outer o = ReadOuter(R"({"x": 4, "n": 5, "seed": 18446744073709551615, "on": false, "name": "ab",
                                "shape": "square", "shapes": ["square", "round"], "inner": {"ys": [0.25, 1]},
                                "pair": "7:9"})");
  EXPECT_EQ(o.x, 4.0);
  EXPECT_EQ(o.n, 5);
  EXPECT_EQ(o.seed, 18446744073709551615ULL);
  EXPECT_FALSE(o.on);
  EXPECT_EQ(o.name, "ab");
  EXPECT_EQ(o.shape, demo::Shape::kSquare);
  EXPECT_EQ(o.shapes, (std::vector<demo::Shape>{demo::Shape::kSquare, demo::Shape::kRound}));
  EXPECT_EQ(o.inner.y, 1.5);  // absent: kept
  EXPECT_EQ(o.inner.ys, (std::vector<double>{0.25, 1.0}));
  EXPECT_EQ(o.pair, (demo::Pair{7, 9}));
  EXPECT_EQ(o.radius_m, 0.5);
}

TEST(Fields, RefusesWhatIsNotDeclaredNamingTheField) {
  EXPECT_EQ(ErrorOf(R"({"z": 1})"), "top.z: unknown field");
  EXPECT_EQ(ErrorOf(R"({"inner": {"w": 1}})"), "top.inner.w: unknown field");
  EXPECT_EQ(ErrorOf(R"({"x": 11})"), "top.x: 11 is outside [0, 10]");
  EXPECT_EQ(ErrorOf(R"({"x": "4"})"), "top.x: expected a number");
  EXPECT_EQ(ErrorOf(R"({"n": 6})"), "top.n: must be in [1, 5]");
  EXPECT_EQ(ErrorOf(R"({"n": 2.5})"), "top.n: expected an integer");
  EXPECT_EQ(ErrorOf(R"({"seed": -1})"), "top.seed: must be >= 0");
  EXPECT_EQ(ErrorOf(R"({"on": 1})"), "top.on: expected true or false");
  EXPECT_EQ(ErrorOf(R"({"name": ""})"), "top.name: must be 1 to 8 characters");
  EXPECT_EQ(ErrorOf(R"({"shape": "oval"})"), "top.shape: unknown value \"oval\" (expected \"round\" or \"square\")");
  EXPECT_EQ(ErrorOf(R"({"shapes": ["round", 3]})"), "top.shapes[1]: expected \"round\" or \"square\"");
  EXPECT_EQ(ErrorOf(R"({"inner": {"ys": []}})"), "top.inner.ys: needs at least 1 value");
  EXPECT_EQ(ErrorOf(R"({"inner": {"ys": [2]}})"), "top.inner.ys[0]: 2 is outside [0, 1]");
  EXPECT_EQ(ErrorOf(R"({"inner": 3})"), "top.inner: expected a JSON object");
  EXPECT_EQ(ErrorOf(R"({"radius_m": 0})"), "top.radius_m: must be > 0 (got 0)");
  EXPECT_EQ(ErrorOf(R"({"pair": 3})"), "top.pair: expected \"a:b\"");
}

TEST(Fields, AFieldThatExistsOnlyUnderAConditionIsRefusedOtherwiseAndNotWritten) {
  EXPECT_EQ(ErrorOf(R"({"shape": "square", "radius_m": 1})"), "top.radius_m: given only when the shape is \"round\"");
  Outer square;
  square.shape = demo::Shape::kSquare;
  const nlohmann::json j = fields::Write(square);
  EXPECT_FALSE(j.contains("radius_m"));
  EXPECT_TRUE(fields::Write(Outer{}).contains("radius_m"));
}

TEST(Fields, WritesEveryFieldSoThatItReadsBack) {
  Outer o;
  o.x = 0.1 + 0.2;  // not a short decimal: the round trip must keep every bit
  o.seed = 12345678901234567ULL;
  o.shapes = {demo::Shape::kSquare};
  o.inner.ys = {0.3, 0.7};
  o.pair = {2, 3};
  const nlohmann::json j = fields::Write(o);
  EXPECT_EQ(j["shape"], "round");
  EXPECT_EQ(j["pair"], "2:3");
  EXPECT_EQ(j["inner"]["y"], 1.5);
  Outer back;
  back.x = 9;
  fields::Read(nlohmann::json::parse(j.dump()), "", back);
  EXPECT_EQ(back, o);
}

TEST(Fields, ChecksTheDeclaredBoundsOfAValueBuiltInCode) {
  Outer o;
  EXPECT_NO_THROW(fields::Check(o, "top"));
  o.inner.y = -1;
  try {
    fields::Check(o, "top");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "top.inner.y: -1 is outside [0, 10]");
  }
  o.inner.y = 1;
  o.shape = demo::Shape::kSquare;
  o.radius_m = -5;  // not a field of a square: not checked
  EXPECT_NO_THROW(fields::Check(o, "top"));
}

TEST(Fields, GivesAJsonSchemaWithTheDefaultsAndBounds) {
  const nlohmann::json s = fields::Schema(Outer{}, "An outer thing.");
  EXPECT_EQ(s["type"], "object");
  EXPECT_EQ(s["additionalProperties"], false);
  EXPECT_EQ(s["description"], "An outer thing.");
  const auto& p = s["properties"];
  EXPECT_EQ(p.size(), 10u);
  EXPECT_EQ(p["x"], (nlohmann::json{{"type", "number"}, {"minimum", 0.0}, {"maximum", 10.0}, {"default", 2.0}, {"description", "The x."}}));
  EXPECT_EQ(p["n"]["type"], "integer");
  EXPECT_EQ(p["n"]["minimum"].dump(), "1");
  EXPECT_EQ(p["name"]["maxLength"], 8);
  EXPECT_EQ(p["shape"]["enum"], (nlohmann::json{"round", "square"}));
  EXPECT_EQ(p["radius_m"]["exclusiveMinimum"], true);
  EXPECT_EQ(p["radius_m"]["description"], "The radius. Given only when the shape is \"round\".");
  EXPECT_EQ(p["inner"]["properties"]["ys"]["minItems"], 1);
  EXPECT_EQ(p["inner"]["properties"]["ys"]["default"], (nlohmann::json{0.1}));
  EXPECT_EQ(p["pair"]["default"], "0:0");
}

TEST(Fields, GivesTheRowsOfTheOptionsReference) {
  const auto rows = fields::RowsOf(fields::Schema(Outer{}, ""), "");
  ASSERT_EQ(rows.size(), 11u);  // inner's two fields in place of inner
  auto find = [&](const std::string& path) {
    for (const auto& r : rows)
      if (r.path == path) return r;
    ADD_FAILURE() << "no row " << path;
    return fields::Row{};
  };
  EXPECT_EQ(find("inner.ys").type, "array of number");
  EXPECT_EQ(find("inner.ys").allowed, "[0, 1]; at least 1");
  EXPECT_EQ(find("radius_m").allowed, "> 0");
  EXPECT_EQ(find("shape").allowed, "round, square");
  EXPECT_EQ(find("name").default_value, "\"demo\"");
  const std::string table = fields::MarkdownTable({find("x")});
  EXPECT_EQ(table,
            "| field | type | default | allowed | meaning |\n|---|---|---|---|---|\n"
            "| `x` | number | `2.0` | [0, 10] | The x. |\n");
}

TEST(Fields, NamesAndValuesOfChoices) {
  EXPECT_EQ(fields::NameOf(demo::kShapes, demo::Shape::kSquare), "square");
  EXPECT_EQ(fields::ValueOf(demo::kShapes, "round", "p"), demo::Shape::kRound);
  EXPECT_THROW(fields::ValueOf(demo::kShapes, "Round", "p"), Error);
  EXPECT_EQ(fields::ListNames(demo::kShapes), "\"round\" or \"square\"");
}

// The DDS form of a declaration: one IDL member per field, in declaration order, nested
// structs first and named after their parent and key, with the bounds in the comments.
struct IdlInner {
  double gain_per_s = 1;
  std::vector<int> steps = {1};
};
struct IdlOuter {
  std::string name = "x";
  bool on = true;
  std::uint64_t seed = 0;
  demo::Shape shape = demo::Shape::kSquare;
  IdlInner inner_loop;
};
template <class V>
void Fields(V& v, IdlInner& o) {
  v.Number("gain_per_s", o.gain_per_s, fields::Above(0), "Gain.");
  v.IntegerList("steps", o.steps, fields::List{fields::Between(1, 9)}, "Steps.");
}
template <class V>
void Fields(V& v, IdlOuter& o) {
  v.Text("name", o.name, fields::Between(1, 8), "Name.");
  v.Bool("on", o.on, "On.");
  if (v.Only(o.on, "seed", "on is true")) v.Unsigned("seed", o.seed, "Seed.");
  v.Enum("shape", o.shape, demo::kShapes, "Shape.");
  v.Object("inner_loop", o.inner_loop, "Inner.");
}

TEST(Fields, GivesTheIdlOfADeclaration) {
  const std::string idl = fields::Idl(IdlOuter{}, "Outer");
  const std::string expected =
      "  struct OuterInnerLoop {\n"
      "    double gain_per_s;  // Gain. Allowed: > 0.\n"
      "    sequence<long long> steps;  // Steps. Allowed: [1, 9].\n"
      "  };\n\n"
      "  struct Outer {\n"
      "    string name;  // Name.\n"
      "    boolean on;  // On.\n"
      "    unsigned long long seed;  // Seed. Read only when on is true.\n"
      "    string shape;  // Shape. Allowed: \"round\" or \"square\".\n"
      "    OuterInnerLoop inner_loop;  // Inner.\n"
      "  };\n\n";
  EXPECT_EQ(idl, expected);
}

}  // namespace
