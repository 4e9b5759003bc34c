// Early-return helpers for absl::Status / absl::StatusOr (Abseil 20220623 ships none).
#pragma once

#include <utility>

#define CG_CONCAT_INNER(a, b) a##b
#define CG_CONCAT(a, b) CG_CONCAT_INNER(a, b)

#define CG_RETURN_IF_ERROR(expr)             \
  do {                                       \
    ::absl::Status cg_status_ = (expr);      \
    if (!cg_status_.ok()) return cg_status_; \
  } while (0)

#define CG_ASSIGN_OR_RETURN(lhs, rexpr) \
  CG_ASSIGN_OR_RETURN_IMPL(CG_CONCAT(cg_status_or_, __LINE__), lhs, rexpr)
#define CG_ASSIGN_OR_RETURN_IMPL(tmp, lhs, rexpr) \
  auto tmp = (rexpr);                             \
  if (!tmp.ok()) return std::move(tmp).status();  \
  lhs = std::move(tmp).value()
