#include "core/ltl/random_formula.h"

#include <utility>

namespace ltlcg::ltl {
namespace {

class Generator {
 public:
  Generator(std::mt19937_64& rng, const std::vector<std::string>& aps,
            const RandomFormulaOptions& options)
      : rng_(rng), aps_(aps), options_(options) {
    for (Op op : options.ops) {
      if (IsUnary(op)) unary_.push_back(op);
      if (IsBinary(op) || IsNary(op)) binary_.push_back(op);
    }
  }

  Formula Draw(int size) {
    const bool can_unary = !unary_.empty() && size >= 2;
    const bool can_binary = !binary_.empty() && size >= 3;
    if (!can_unary && !can_binary) return Leaf();
    const std::size_t choices = (can_unary ? unary_.size() : 0) + (can_binary ? binary_.size() : 0);
    std::size_t pick = Uniform(choices);
    if (can_unary && pick < unary_.size()) {
      return Formula::Make(unary_[pick], {Draw(size - 1)});
    }
    if (can_unary) pick -= unary_.size();
    const int left = 1 + static_cast<int>(Uniform(static_cast<std::size_t>(size - 2)));
    Formula a = Draw(left);
    Formula b = Draw(size - 1 - left);
    return Formula::Make(binary_[pick], {std::move(a), std::move(b)});
  }

 private:
  std::size_t Uniform(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }

  Formula Leaf() {
    const bool constant =
        aps_.empty() || std::bernoulli_distribution(options_.constant_probability)(rng_);
    if (constant) return Formula::Constant(Uniform(2) == 0);
    return Formula::Ap(aps_[Uniform(aps_.size())]);
  }

  std::mt19937_64& rng_;
  const std::vector<std::string>& aps_;
  const RandomFormulaOptions& options_;
  std::vector<Op> unary_, binary_;
};

}  // namespace

Formula RandomFormula(std::mt19937_64& rng, const std::vector<std::string>& aps, int tree_size,
                      const RandomFormulaOptions& options) {
  return Generator(rng, aps, options).Draw(tree_size < 1 ? 1 : tree_size);
}

}  // namespace ltlcg::ltl
