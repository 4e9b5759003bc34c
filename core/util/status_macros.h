// Early-return helpers for absl::Status and absl::StatusOr (Debian's Abseil 20220623 ships
// none). For the core libraries' .cc files; headers keep them out of their interfaces.
//
//   LTLCG_RETURN_IF_ERROR(DoThing());             returns the status if it is not OK
//   LTLCG_ASSIGN_OR_RETURN(auto x, MakeThing());  same for a StatusOr, else moves its value
#pragma once

#include <utility>

#include "absl/status/status.h"

#define LTLCG_STATUS_CONCAT_INNER(a, b) a##b
#define LTLCG_STATUS_CONCAT(a, b) LTLCG_STATUS_CONCAT_INNER(a, b)

#define LTLCG_RETURN_IF_ERROR(expr)                \
  do {                                             \
    ::absl::Status ltlcg_status_ = (expr);         \
    if (!ltlcg_status_.ok()) return ltlcg_status_; \
  } while (0)

#define LTLCG_ASSIGN_OR_RETURN(lhs, expr) \
  LTLCG_ASSIGN_OR_RETURN_IMPL(LTLCG_STATUS_CONCAT(ltlcg_status_or_, __LINE__), lhs, expr)
#define LTLCG_ASSIGN_OR_RETURN_IMPL(tmp, lhs, expr) \
  auto tmp = (expr);                                \
  if (!tmp.ok()) return std::move(tmp).status();    \
  lhs = *std::move(tmp)
