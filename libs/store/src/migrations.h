// The schema migrations of db/migrations, embedded at build time, in version order.
#pragma once

#include <string_view>
#include <vector>

namespace evogait::store {

struct Migration {
  int version;
  std::string_view file;
  std::string_view sql;
};
const std::vector<Migration>& Migrations();

}  // namespace evogait::store
