#include "size/formula_size_field.hpp"

#include <memory>

#include <muParser.h>

#include "size/per_thread_cache.hpp"

namespace rebay {

namespace {

// One thread's parser; x and y live next to it so the parser's variable pointers stay valid.
struct FormulaEvaluator {
  double x = 0.0, y = 0.0, z = 0.0;
  mu::Parser parser;

  explicit FormulaEvaluator(const std::string& expression) {
    parser.DefineVar("x", &x);
    parser.DefineVar("y", &y);
    parser.DefineVar("z", &z);
    parser.SetExpr(expression);
  }
};

std::unique_ptr<FormulaEvaluator> compile(const std::string& expression) {
  try {
    auto evaluator = std::make_unique<FormulaEvaluator>(expression);
    evaluator->parser.Eval();  // muParser parses on the first evaluation, then uses its bytecode
    return evaluator;
  } catch (const mu::Parser::exception_type& e) {
    throw FormulaError(e.GetMsg(), e.GetPos());
  }
}

}  // namespace

FormulaSizeField::FormulaSizeField(std::string expression)
    : expression_(std::move(expression)), cache_id_(new_cache_owner_id()) {
  if (expression_.find_first_not_of(" \t") == std::string::npos)
    throw FormulaError("the expression is empty", 0);
  compile(expression_);  // reports a syntax error now, not at the first query
}

double FormulaSizeField::size(const Vec2& x) const { return size3(Vec3(x.x(), x.y(), 0.0)); }

double FormulaSizeField::size3(const Vec3& x) const {
  FormulaEvaluator& e =
      PerThreadCache<FormulaEvaluator>::get(cache_id_, [&] { return compile(expression_); });
  e.x = x.x();
  e.y = x.y();
  e.z = x.z();
  try {
    return e.parser.Eval();
  } catch (const mu::Parser::exception_type& error) {
    REBAY_FAIL("formula '" << expression_ << "': " << error.GetMsg());
  }
}

}  // namespace rebay
