// The indicator table is the one definition of a trial's indicators: every indicator the
// project promises is in it, and every output is derived from it (JSON, database columns, CSV
// columns, the DDS result message and the OpenAPI schema), so none can lack one.
#include "evogait/sim/indicator_table.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <set>
#include <string>

#include "evogait/dds/convert.h"
#include "evogait/sim/trial_json.h"
#include "evogait/store/store.h"
#include "openapi.h"
#include "views.h"

namespace evogait::sim {
namespace {

// The indicators the README and the API documentation promise, written out here on purpose:
// the table must hold at least these.
const std::set<std::string> kPromised = {"distance_m",
                                         "speed_mps",
                                         "lateral_deviation_m",
                                         "accumulated_deviation_m",
                                         "fell",
                                         "fall_time_s",
                                         "gait_time_s",
                                         "sim_time_s",
                                         "max_tilt_deg",
                                         "min_torso_height_m",
                                         "physics_steps",
                                         "foot_slip_mps",
                                         "flight_share",
                                         "step_frequency_hz",
                                         "step_length_m",
                                         "mechanical_work_j",
                                         "cost_of_transport",
                                         "fitness"};

std::set<std::string> TableNames() {
  std::set<std::string> names;
  for (const auto& spec : kIndicators) names.insert(std::string(spec.name));
  return names;
}

// A result with a distinct value in every indicator.
TrialResult Distinct() {
  TrialResult r;
  double v = 0.5;
  for (const auto& spec : kIndicators)
    spec.set(r, spec.kind == IndicatorKind::kFlag ? 1.0 : (v += 1.0));
  return r;
}

}  // namespace

// Every promised indicator is in the table once, with a unit and a meaning; names are unique.
TEST(IndicatorTable, HoldsEveryPromisedIndicator) {
  EXPECT_EQ(TableNames().size(), kIndicators.size()) << "duplicate names";
  for (const auto& name : kPromised) EXPECT_TRUE(FindIndicator(name)) << name;
  for (const auto& spec : kIndicators) {
    EXPECT_FALSE(spec.unit.empty()) << spec.name;
    EXPECT_FALSE(spec.meaning.empty()) << spec.name;
  }
  EXPECT_EQ(FindIndicator("no_such_indicator"), nullptr);
}

// Each accessor reads and writes its own member: setting one indicator changes that one only.
TEST(IndicatorTable, AccessorsAreIndependent) {
  for (const auto& spec : kIndicators) {
    TrialResult r;
    const TrialResult before = r;
    spec.set(r, 1.0);
    EXPECT_EQ(spec.get(r), 1.0) << spec.name;
    for (const auto& other : kIndicators) {
      if (other.name != spec.name) {
        EXPECT_EQ(other.get(r), other.get(before)) << spec.name << " changed " << other.name;
      }
    }
  }
}

// JSON: one key per indicator with the right JSON type, and back without loss.
TEST(IndicatorTable, JsonHasEveryIndicator) {
  const TrialResult r = Distinct();
  const auto j = ToJson(r);
  std::set<std::string> keys;
  for (const auto& item : j.items()) keys.insert(item.key());
  EXPECT_EQ(keys, TableNames());
  for (const auto& spec : kIndicators) {
    const auto& v = j[std::string(spec.name)];
    switch (spec.kind) {
      case IndicatorKind::kFlag:
        EXPECT_TRUE(v.is_boolean()) << spec.name;
        break;
      case IndicatorKind::kCount:
        EXPECT_TRUE(v.is_number_integer()) << spec.name;
        break;
      case IndicatorKind::kReal:
        EXPECT_TRUE(v.is_number_float()) << spec.name;
        break;
    }
  }
  const TrialResult back = TrialResultFromJson(j, "r");
  for (const auto& spec : kIndicators) EXPECT_EQ(spec.get(back), spec.get(r)) << spec.name;
}

// The database has a column for every indicator (read from SQLite's own schema).
TEST(IndicatorTable, DatabaseHasEveryIndicator) {
  const auto path = (std::filesystem::temp_directory_path() /
                     ("evogait-ind-" + std::to_string(getpid()) + ".sqlite"))
                        .string();
  std::filesystem::remove(path);
  store::Store::Open(path);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "SELECT name FROM pragma_table_info('evaluations')", -1, &s, nullptr);
  std::set<std::string> columns;
  while (sqlite3_step(s) == SQLITE_ROW)
    columns.insert(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)));
  sqlite3_finalize(s);
  sqlite3_close(db);
  std::filesystem::remove(path);
  for (const auto& name : TableNames()) EXPECT_TRUE(columns.count(name)) << "no column " << name;
}

// The API's CSV has a column for every indicator.
TEST(IndicatorTable, CsvHasEveryIndicator) {
  const auto columns = gateway::EvaluationCsvColumns();
  const std::set<std::string> set(columns.begin(), columns.end());
  for (const auto& name : TableNames()) EXPECT_TRUE(set.count(name)) << "no CSV column " << name;
  EXPECT_EQ(set.size(), columns.size()) << "duplicate CSV columns";
}

// The DDS result message carries every indicator by name, and converts back without loss.
TEST(IndicatorTable, DdsMessageHasEveryIndicator) {
  const TrialResult r = Distinct();
  msg::EvaluationResult m;
  sim::JobResult job;
  job.result = r;
  dds::FillResult(job, m);
  std::set<std::string> names;
  for (const auto& i : m.indicators()) names.insert(i.name());
  EXPECT_EQ(names, TableNames());
  const TrialResult back = dds::ResultFromMsg(m);
  for (const auto& spec : kIndicators) EXPECT_EQ(spec.get(back), spec.get(r)) << spec.name;
  // A message lacking one (a worker of another version) is refused, not read as zero.
  auto partial = m.indicators();
  partial.pop_back();
  m.indicators(partial);
  try {
    dds::ResultFromMsg(m);
    ADD_FAILURE() << "a missing indicator was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUnsupportedVersion);
  }
}

// The OpenAPI schema of the indicators lists every one, with its type, as required.
TEST(IndicatorTable, OpenApiSchemaHasEveryIndicator) {
  const auto& schema = gateway::OpenApiDocument()["components"]["schemas"]["Indicators"];
  std::set<std::string> properties, required;
  for (const auto& item : schema["properties"].items()) properties.insert(item.key());
  for (const auto& r : schema["required"]) required.insert(r.get<std::string>());
  EXPECT_EQ(properties, TableNames());
  EXPECT_EQ(required, TableNames());
  EXPECT_EQ(schema["properties"]["fell"]["type"], "boolean");
  EXPECT_EQ(schema["properties"]["physics_steps"]["type"], "integer");
  EXPECT_EQ(schema["properties"]["speed_mps"]["type"], "number");
}

}  // namespace evogait::sim
