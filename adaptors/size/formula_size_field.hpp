// The `formula` size field: h(x, y) written in the case file, e.g. "0.02 + 0.1 * sqrt(x^2 + y^2)",
// parsed by muParser and evaluated from its bytecode.
//
// muParser's parser objects are not thread-safe, so each thread evaluates with its own parser
// (PerThreadCache, created on the thread's first query); the field itself is const and shared.
#pragma once

#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "size/size_field.hpp"

namespace rebay {

// A formula that does not parse: muParser's message and the 0-based position in the expression.
class FormulaError : public Error {
 public:
  FormulaError(const std::string& message, int position) : Error(message), position_(position) {}
  int position() const { return position_; }

 private:
  int position_;
};

class FormulaSizeField final : public SizeField {
 public:
  // Parses `expression` in the variables x and y (muParser's functions and constants: sqrt, exp,
  // sin, abs, min, max, _pi, ...). Throws FormulaError if it does not parse.
  explicit FormulaSizeField(std::string expression);

  double size(const Vec2& x) const override;
  double size3(const Vec3& x) const override;  // with z defined (z = 0 in size())
  std::string name() const override { return "formula"; }
  const std::string& expression() const { return expression_; }

 private:
  std::string expression_;
  std::uint64_t cache_id_;
};

}  // namespace rebay
