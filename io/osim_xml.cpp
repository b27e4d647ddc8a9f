#include "io/osim_xml.hpp"

#include <algorithm>
#include <cmath>

#include "io/text.hpp"

namespace girdle::osim {

Source::Source(std::string name, const std::string& text) : name_(std::move(name)) {
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') newlines_.push_back(static_cast<std::ptrdiff_t>(i));
}

int Source::line(const pugi::xml_node& n) const {
  const std::ptrdiff_t off = n.offset_debug();
  if (off < 0) return 0;
  return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), off) - newlines_.begin());
}

void Source::fail(const pugi::xml_node& n, const std::string& element, const std::string& field,
                  const std::string& problem) const {
  throw ModelError(element, field, problem, name_, line(n));
}

void Source::unsupported(const pugi::xml_node& n, const std::string& element, const std::string& field,
                         const std::string& problem) const {
  const int at = line(n);
  if (unsupported_.empty()) first_unsupported_line_ = at;
  unsupported_.push_back("line " + std::to_string(at) + ": " + ModelError(element, field, problem).what());
}

void Source::throwIfUnsupported() const {
  if (unsupported_.empty()) return;
  std::string list = std::to_string(unsupported_.size()) + " element(s) girdle does not import:";
  for (const std::string& u : unsupported_) list += "\n  " + u;
  throw ModelError("OpenSim model", "", list, name_, first_unsupported_line_);
}

std::string elementName(const pugi::xml_node& n) {
  return std::string(n.name()) + " " + (n.attribute("name") ? std::string(n.attribute("name").value()) : "(unnamed)");
}

std::vector<double> numbersOf(const Source& src, const pugi::xml_node& owner, const std::string& element,
                              const char* field, std::size_t count, const std::vector<double>* fallback) {
  const pugi::xml_node n = owner.child(field);
  if (!n) {
    if (fallback) return *fallback;
    src.fail(owner, element, field, "is missing");
  }
  const NumberList list = readNumberList(n.text().get());
  if (list.bad_word) src.fail(n, element, field, "'" + *list.bad_word + "' is not a finite number");
  const std::vector<double>& v = list.values;
  if (v.size() != count)
    src.fail(
        n, element, field,
        "needs " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", has " + std::to_string(v.size()));
  return v;
}

std::vector<double> numbersOf(const Source& src, const pugi::xml_node& owner, const char* field, std::size_t count,
                              const std::vector<double>* fallback) {
  return numbersOf(src, owner, elementName(owner), field, count, fallback);
}

Vec3 vec3Of(const Source& src, const pugi::xml_node& owner, const char* field, bool required) {
  static const std::vector<double> zero{0.0, 0.0, 0.0};
  const std::vector<double> v = numbersOf(src, owner, field, 3, required ? nullptr : &zero);
  return {v[0], v[1], v[2]};
}

double numberOf(const Source& src, const pugi::xml_node& owner, const char* field, double fallback) {
  const std::vector<double> f{fallback};
  return numbersOf(src, owner, field, 1, &f)[0];
}

bool boolOf(const Source& src, const pugi::xml_node& owner, const char* field) {
  const pugi::xml_node n = owner.child(field);
  if (!n) return false;
  const std::string t = trim(n.text().get());
  if (t == "true") return true;
  if (t == "false" || t.empty()) return false;
  src.fail(n, elementName(owner), field, "must be true or false, is '" + t + "'");
}

std::string lastComponent(const std::string& path) {
  const std::string t = trim(path);
  const auto slash = t.find_last_of('/');
  return slash == std::string::npos ? t : t.substr(slash + 1);
}

}  // namespace girdle::osim
