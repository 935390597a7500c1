// The foldkit face of CLI11 (core/cli.hpp): the one library file that
// compiles CLI11's option machinery, so that the tools do not each compile
// it again (results/demo/BUILD.md has the compile times).
#include "core/cli.hpp"

#include <CLI/CLI.hpp>

namespace foldkit::cli {

Check::Check(std::shared_ptr<const CLI::Validator> validator) : validator_(std::move(validator)) {}

Check Range(int lo, int hi) {
  return Check(std::make_shared<const CLI::Validator>(CLI::Range(lo, hi)));
}
Check Range(double lo, double hi) {
  return Check(std::make_shared<const CLI::Validator>(CLI::Range(lo, hi)));
}
Check IsMember(std::initializer_list<std::string> values) {
  return Check(std::make_shared<const CLI::Validator>(CLI::IsMember(std::vector(values))));
}
Check IsMember(std::initializer_list<int> values) {
  return Check(std::make_shared<const CLI::Validator>(CLI::IsMember(std::vector(values))));
}
Check Custom(std::function<std::string(std::string&)> check, const std::string& description) {
  return Check(std::make_shared<const CLI::Validator>(std::move(check), description));
}
// CLI11's own PositiveNumber reports "not in range 0.000000 to" DBL_MAX
// printed with %f (309 digits); these say what is wrong, with the same
// --help type names (POSITIVE, NONNEGATIVE).
namespace {
std::shared_ptr<const CLI::Validator> sign_check(bool zero_allowed) {
  return std::make_shared<const CLI::Validator>(
      [zero_allowed](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v)) return "Value " + text + " is not a number";
        if (v < 0 || (v == 0 && !zero_allowed))
          return "Value " + text + (zero_allowed ? " is negative" : " is not positive");
        return std::string();
      },
      zero_allowed ? "NONNEGATIVE" : "POSITIVE");
}
}  // namespace
const Check PositiveNumber(sign_check(false));
const Check NonNegativeNumber(sign_check(true));

Option* Option::check(const Check& check) {
  option_->check(check.validator());
  return this;
}
Option* Option::capture_default_str() {
  option_->capture_default_str();
  return this;
}
Option* Option::required(bool value) {
  option_->required(value);
  return this;
}
Option* Option::excludes(Option* other) {
  option_->excludes(other->option_);
  return this;
}
Option* Option::expected(int count) {
  option_->expected(count);
  return this;
}
Option* Option::expected(int min, int max) {
  option_->expected(min, max);
  return this;
}
Option* Option::allow_extra_args(bool value) {
  option_->allow_extra_args(value);
  return this;
}
Option* Option::take_all() {
  option_->take_all();
  return this;
}
Option* Option::delimiter(char separator) {
  option_->delimiter(separator);
  return this;
}
Option* Option::type_name(const std::string& name) {
  option_->type_name(name);
  return this;
}
std::size_t Option::count() const {
  return option_->count();
}
std::string Option::get_name() const {
  return option_->get_name();
}

Option* App::wrap(CLI::Option* option) {
  return &options_.emplace_back(option);
}

template <typename T>
Option* App::add_option(const std::string& names, T& variable, const std::string& description) {
  return wrap(app_->add_option(names, variable, description));
}
template Option* App::add_option(const std::string&, std::string&, const std::string&);
template Option* App::add_option(const std::string&, int&, const std::string&);
template Option* App::add_option(const std::string&, long&, const std::string&);
template Option* App::add_option(const std::string&, long long&, const std::string&);
template Option* App::add_option(const std::string&, unsigned&, const std::string&);
template Option* App::add_option(const std::string&, unsigned long&, const std::string&);
template Option* App::add_option(const std::string&, double&, const std::string&);
template Option* App::add_option(const std::string&, std::vector<std::string>&, const std::string&);
template Option* App::add_option(const std::string&, std::vector<int>&, const std::string&);
template Option* App::add_option(const std::string&, std::vector<double>&, const std::string&);
template Option* App::add_option(const std::string&, std::vector<std::vector<std::string>>&,
                                 const std::string&);

Option* App::add_flag(const std::string& names, bool& flag, const std::string& description) {
  return wrap(app_->add_flag(names, flag, description));
}

}  // namespace foldkit::cli
