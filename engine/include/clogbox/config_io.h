// Config <-> text: the table of every settable field (one name per field, the same for the
// command-line flag, the JSON config key and validate()'s error field), parsing a field from a
// flag's text, and JSON config files. JSON stays an implementation detail: the API is strings.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "clogbox/config.h"

namespace clogbox {

// kChoice: one of a few names (ConfigFieldInfo::choices), e.g. --walls edge|box.
enum class FieldType { kReal, kInteger, kUnsigned, kBool, kShape, kCriterion, kProtocol, kChoice };

struct ConfigFieldInfo {
  std::string name;  // "grain-size": flag --grain-size, JSON key "grain-size", validate() field
  FieldType type;
  std::string help;                       // one line, with the unit
  std::vector<std::string> choices = {};  // kChoice only: the allowed names, in enum order
};

// Every settable Config field, in the order of Config's declaration.
const std::vector<ConfigFieldInfo>& config_fields();
const ConfigFieldInfo* find_config_field(std::string_view name);

// Sets `name` from the text of a flag ("3.5", "square", "true"). Returns an error message naming
// the value and what is allowed, or nothing on success. Range checks are validate()'s job.
std::optional<std::string> set_config_field(Config& config, std::string_view name,
                                            std::string_view text);
// The field's value as text, parseable by set_config_field (numbers round-trip exactly).
std::string get_config_field(const Config& config, std::string_view name);

// A config file (or config text) that cannot be used; the message names the file and the key.
struct ConfigFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The whole configuration as a JSON object, one key per field (keys as in config_fields()).
std::string config_to_json(const Config& config, int indent = 2);

// Reads a JSON object over `base`: keys present replace base's values, absent keys keep them.
// Unknown keys, wrong types and malformed JSON throw ConfigFileError naming `source` and the key.
Config config_from_json(std::string_view text, const std::string& source, const Config& base = {});

// config_from_json of a file's contents; a missing or unreadable file throws ConfigFileError too.
Config load_config_file(const std::string& path, const Config& base = {});

// validate()'s errors of the fields whose value came from config file `path` (the ones
// `from_file`, the file read over the defaults, changes, unless a flag in `flag_fields` set them
// again) name the file and key as the file's own errors do: "f.json: key 'friction': -1; ...".
void name_config_file(std::vector<ConfigError>& errors, const std::string& path,
                      const Config& from_file, const std::vector<std::string>& flag_fields);

// The fields whose values differ between a and b (by their text), in field order.
std::vector<std::string> config_differences(const Config& a, const Config& b);

// Strict parse of a whole string as a double / integer (no trailing characters).
std::optional<double> parse_double(std::string_view text);
std::optional<int64_t> parse_int(std::string_view text);
std::optional<uint64_t> parse_uint(std::string_view text);

// The checks of the command-line values that are not Config fields (--run-index, --timeout,
// ...), shared by both programs so a bad value reads the same in each: nothing when `text` is a
// whole integer / finite number from lo to hi, else "'<text>' is not an integer; allowed: 0 to
// 4096" (an unbounded side reads "integers >= 0"). check_config_text() is set_config_field()'s
// message for a field's text, without a Config.
std::optional<std::string> check_integer_text(std::string_view text, int64_t lo, int64_t hi);
std::optional<std::string> check_real_text(std::string_view text, double lo, double hi);
std::optional<std::string> check_config_text(std::string_view name, std::string_view text);
// Nothing when a file can be created at `path` (its directory exists and is writable, the path
// is not a directory), else why not: "/x/v.png: directory /x does not exist". Output paths are
// checked before the work that ends in writing them, so a typo costs nothing.
std::optional<std::string> check_output_file(const std::string& path);
// `text` with control characters written as \n, \t, \xNN: a value quoted in a message (or a
// whole message) keeps the message on one line.
std::string escape_control(std::string_view text);

}  // namespace clogbox
