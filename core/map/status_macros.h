// Early-return helpers for absl::StatusOr inside core/map (private to the module; the names
// carry MAP_ so another module's macros cannot collide with them).
#pragma once

#include <utility>

#define LTLCG_MAP_CONCAT_INNER(a, b) a##b
#define LTLCG_MAP_CONCAT(a, b) LTLCG_MAP_CONCAT_INNER(a, b)

// LTLCG_MAP_ASSIGN_OR_RETURN(auto x, Expr()): returns Expr()'s status if it is not OK.
#define LTLCG_MAP_ASSIGN_OR_RETURN(lhs, expr) \
  LTLCG_MAP_ASSIGN_OR_RETURN_IMPL(LTLCG_MAP_CONCAT(status_or_, __LINE__), lhs, expr)
#define LTLCG_MAP_ASSIGN_OR_RETURN_IMPL(tmp, lhs, expr) \
  auto tmp = (expr);                                    \
  if (!tmp.ok()) return tmp.status();                   \
  lhs = *std::move(tmp)

#define LTLCG_MAP_RETURN_IF_ERROR(expr)  \
  do {                                   \
    const absl::Status status_ = (expr); \
    if (!status_.ok()) return status_;   \
  } while (0)
