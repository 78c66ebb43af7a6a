// The error a user can fix: a file, field, option or grid (the CLI's exit
// code 2). It lives with the engine, which raises it for grids, problems and
// backends; everything else that fails is another std::exception (exit 1).
//
// It carries what it is about, so that each front end can word it in its own
// terms: the ids of the fields it names (the options' names as the library
// spells them, "soc_grid", "backend", "work_group_size"), and the file and
// line it is about. The text names each field as {id}; what() writes the id
// itself (a C++ or Python user's name for it), worded() whatever a front end
// calls it (the CLI: --soc-grid). No front-end word appears in the engine's
// texts (tests/engine_only).
#pragma once

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hevdp {

class InputError : public std::runtime_error {
 public:
  struct About {
    std::vector<std::string> fields;  // ids named in the text as {id}, the first the main one
    std::string file;                 // empty: no file
    unsigned line = 0;                // 0: no line
  };
  using Namer = std::function<std::string(const std::string& field)>;

  // A text that names its subject in words (a file and line, a JSON path).
  explicit InputError(const std::string& text) : InputError(About{}, text) {}
  InputError(About about, std::string text)
      : std::runtime_error(replace_fields(text, about.fields, [](const std::string& f) { return f; })),
        about_(std::move(about)),
        text_(std::move(text)) {}

  const std::vector<std::string>& fields() const { return about_.fields; }
  const std::string& file() const { return about_.file; }
  unsigned line() const { return about_.line; }
  const About& about() const { return about_; }
  const std::string& text() const { return text_; }  // with its {id} placeholders

  // The text with each field named as `name` names it.
  std::string worded(const Namer& name) const { return replace_fields(text_, about_.fields, name); }

  // The same error with field `id` named as `as` says (a text that may name
  // fields as {id} too, listed in as_fields): a model maps the engine's
  // generic grids to its own.
  InputError with_field_as(const std::string& id, const std::string& as, const std::vector<std::string>& as_fields) const {
    About a = about_;
    const auto at = std::find(a.fields.begin(), a.fields.end(), id);
    if (at == a.fields.end()) return *this;
    a.fields.insert(a.fields.erase(at), as_fields.begin(), as_fields.end());
    return InputError(std::move(a), replace_fields(text_, {id}, [&as](const std::string&) { return as; }));
  }

  // The same error about `field` where it names none (a loader's, which does not know the field it was given in).
  InputError about_field_if_none(const std::string& field) const {
    if (!about_.fields.empty()) return *this;
    About a = about_;
    a.fields = {field};
    return InputError(std::move(a), text_);
  }

  // The same error with `prefix` before its text (a caller's context, which may name fields as {id} too).
  InputError prefixed(const std::string& prefix, const std::vector<std::string>& more_fields = {}) const {
    About a = about_;
    a.fields.insert(a.fields.begin(), more_fields.begin(), more_fields.end());
    return InputError(std::move(a), prefix + text_);
  }

 private:
  static std::string replace_fields(std::string text, const std::vector<std::string>& fields, const Namer& name) {
    for (const std::string& f : fields) {
      const std::string mark = "{" + f + "}";
      const std::string by = name(f);
      for (std::size_t at = text.find(mark); at != std::string::npos; at = text.find(mark, at + by.size()))
        text.replace(at, mark.size(), by);
    }
    return text;
  }

  About about_;
  std::string text_;
};

// A notice's text (the backend's warning when `auto` falls back to the CPU)
// names fields as {id} too, without a list of them: each {id} of lower-case
// letters and '_' is named as `name` names it.
inline std::string word_notice(const std::string& text, const InputError::Namer& name) {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t open = text.find('{', at);
    const std::size_t close = open == std::string::npos ? open : text.find('}', open);
    if (close == std::string::npos) break;
    const std::string id = text.substr(open + 1, close - open - 1);
    const bool is_id = !id.empty() && id.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos;
    out += text.substr(at, open - at) + (is_id ? name(id) : text.substr(open, close - open + 1));
    at = close + 1;
  }
  return out + text.substr(std::min(at, text.size()));
}

// An error about one field: InputError(about_field("soc_grid"), "{soc_grid} ...").
inline InputError::About about_field(std::string field) { return {{std::move(field)}, {}, 0}; }

}  // namespace hevdp
