// SPDX-License-Identifier: MIT
// The module edge: yaml-cpp is called, and its exceptions caught, only here
// and below. Order of checks: control bytes, YAML syntax, document shape,
// version, every key (binder, read mode), then cross-field rules when the
// keys were clean.
#include "bind.h"
#include "binder_read.h"
#include "cross_checks.h"
#include "scalar.h"
#include "yaml_documents.h"

#include <bb/config/config.h>
#include <bb/config/yaml_document.h>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <system_error>

namespace bb {

namespace {

constexpr off_t kMaxFileSize = 1 << 20;
// Control bytes listed one by one before the rest are summed up: a binary
// file given by mistake would otherwise print a line per byte.
constexpr std::size_t kMaxControlErrors = 10;

void add(std::vector<ConfigError> &errors, const std::string &file, cfg::Pos p, std::string path, std::string reason)
{
	errors.push_back(ConfigError{file, p.line, p.column, std::move(path), std::move(reason)});
}

// An unsupported version makes every other key meaningless: report it alone.
bool versionSupported(const YAML::Node &root, const std::string &file, int version,
		      std::vector<ConfigError> &errors)
{
	for (auto it = root.begin(); it != root.end(); ++it) {
		if (!it->first.IsScalar() || it->first.Scalar() != "version")
			continue;
		int64_t v = 0;
		const YAML::Node value = it->second;
		if (value.IsScalar() && value.Tag() == "?" && cfg::parseInt(value.Scalar(), v) && v != version) {
			add(errors, file, cfg::posOf(value.Mark()), "version",
			    "unsupported version " + value.Scalar() + " (this bridgebox reads version " +
				    std::to_string(version) + ")");
			return false;
		}
		return true; // other problems are the binder's to report
	}
	return true;
}

std::string describeChar(const std::string &text, int pos)
{
	if (pos < 0 || static_cast<std::size_t>(pos) >= text.size())
		return "end of input";
	const unsigned char c = static_cast<unsigned char>(text[static_cast<std::size_t>(pos)]);
	if (c >= 0x20 && c < 0x7f)
		return std::string("'") + static_cast<char>(c) + "'";
	char buf[16];
	std::snprintf(buf, sizeof(buf), "byte 0x%02x", c);
	return buf;
}

// yaml-cpp would decode UTF-16 and UTF-32 (every ASCII character then comes
// with NUL bytes): say what the file is rather than list its NULs.
bool notUtf16or32(const std::string &text, const std::string &file, std::vector<ConfigError> &errors)
{
	const bool bom16or32 = text.compare(0, 2, "\xfe\xff") == 0 || text.compare(0, 2, "\xff\xfe") == 0 ||
			       text.compare(0, 4, std::string("\0\0\xfe\xff", 4)) == 0;
	if (bom16or32)
		add(errors, file, {}, "", "UTF-16 or UTF-32 text (it starts with a byte order mark); save it as UTF-8");
	return !bom16or32;
}

// Every control byte, at its line:col, before yaml-cpp sees the text (see
// findControlBytes() for why).
bool noControlBytes(const std::string &text, const std::string &file, std::vector<ConfigError> &errors)
{
	std::size_t total = 0;
	const std::vector<cfg::ControlByte> found = cfg::findControlBytes(text, kMaxControlErrors + 1, &total);
	for (std::size_t i = 0; i < found.size() && i < kMaxControlErrors; ++i) {
		char hex[8];
		std::snprintf(hex, sizeof(hex), "0x%02x", found[i].byte);
		add(errors, file, cfg::posOf(found[i].at), "",
		    std::string("control character ") + hex + " (" + cfg::controlName(found[i].byte) +
			    ") is not allowed (of the control characters only tab, CR and LF are)");
	}
	if (total > kMaxControlErrors)
		add(errors, file, cfg::posOf(found[kMaxControlErrors].at), "",
		    std::to_string(total - kMaxControlErrors) + " more control characters from here on");
	return total == 0;
}

void load(const std::string &text, const std::string &file, int version, const cfg::BindRoot &bind,
	  const cfg::CrossCheck &cross, std::vector<ConfigError> &errors)
{
	if (!notUtf16or32(text, file, errors) || !noControlBytes(text, file, errors))
		return;
	YAML::Node root;
	try {
		const cfg::DocumentScan scan = cfg::scanDocuments(text);
		if (scan.stuck) {
			add(errors, file, cfg::posOf(scan.stuck_at), "",
			    "YAML syntax error: unexpected " + describeChar(text, scan.stuck_at.pos));
			return;
		}
		if (scan.count > 1) {
			add(errors, file, cfg::posOf(scan.second), "",
			    "more than one YAML document; a configuration file holds exactly one");
			return;
		}
		root = YAML::Load(text);
	} catch (const YAML::DeepRecursion &e) {
		add(errors, file, cfg::posOf(e.mark), "",
		    "YAML syntax error: nested more than " + std::to_string(e.depth() - 1) + " levels deep");
		return;
	} catch (const YAML::ParserException &e) {
		add(errors, file, cfg::posOf(e.mark), "", "YAML syntax error: " + e.msg);
		return;
	}
	if (root.IsNull()) {
		add(errors, file, {}, "",
		    "empty file; expected a mapping that starts with 'version: " + std::to_string(version) + "'");
		return;
	}
	if (!root.IsMap()) {
		add(errors, file, cfg::posOf(root.Mark()), "",
		    std::string("expected a mapping at the top level, got ") + (root.IsSequence() ? "a list" : "a scalar"));
		return;
	}
	if (!versionSupported(root, file, version, errors))
		return;

	cfg::PositionMap positions;
	cfg::ReadBackend be(root, file, errors, positions);
	cfg::Binder b(be);
	bind(b);
	be.finish();
	if (errors.empty() && cross)
		cross(positions, file, errors);
	// File order (unknown keys are found when their mapping closes).
	std::stable_sort(errors.begin(), errors.end(), [](const ConfigError &a, const ConfigError &b) {
		return a.line != b.line ? a.line < b.line : a.column < b.column;
	});
}

} // namespace

namespace cfg {

int loadDocument(std::string_view text, const std::string &file, int version, const BindRoot &bind,
		 const CrossCheck &cross, std::vector<ConfigError> &errors)
{
	errors.clear();
	try {
		load(std::string(text), file, version, bind, cross, errors);
		if (errors.empty())
			return 0;
	} catch (const YAML::Exception &e) {
		add(errors, file, posOf(e.mark), "", "YAML error: " + e.msg);
	} catch (const std::exception &e) {
		add(errors, file, {}, "", std::string("internal error: ") + e.what());
	}
	return -EINVAL;
}

} // namespace cfg

int loadConfigString(std::string_view text, const std::string &display_name, Config &out,
		     std::vector<ConfigError> &errors)
{
	Config cfg;
	const int ret = cfg::loadDocument(
		text, display_name, kConfigVersion, [&cfg](cfg::Binder &b) { cfg::bindConfig(b, cfg); },
		[&cfg](const cfg::PositionMap &pos, const std::string &file, std::vector<ConfigError> &errs) {
			cfg::checkCrossFields(cfg, pos, file, errs);
		},
		errors);
	if (ret == 0)
		out = std::move(cfg);
	return ret;
}

namespace {

// What a file that is not a regular one is, for the error.
const char *notRegularKind(mode_t mode)
{
	if (S_ISDIR(mode))
		return "a directory";
	if (S_ISFIFO(mode))
		return "a FIFO (named pipe)";
	if (S_ISCHR(mode))
		return "a character device";
	if (S_ISBLK(mode))
		return "a block device";
	if (S_ISSOCK(mode))
		return "a socket";
	return "an unknown kind of file";
}

int notRegular(mode_t mode, std::string *why)
{
	*why = std::string(notRegularKind(mode)) + ", not a regular file";
	// -EBADFD for the rest, as systemd's stat_verify_regular() does.
	return S_ISDIR(mode) ? -EISDIR : -EBADFD;
}

int fromErrno(int err, std::string *why)
{
	*why = std::error_code(err, std::generic_category()).message();
	return -err;
}

std::string limitText()
{
	return "the limit is " + std::to_string(kMaxFileSize) + " bytes (" + std::to_string(kMaxFileSize >> 20) +
	       " MiB)";
}

// Only a regular file is read. A FIFO blocks open() and read() until a writer
// comes (check-config on one hung for ever), a device may never end, and
// opening some acts (a serial port raises DTR, a watchdog arms): so what
// stat() says is not a regular file is not even opened, and the open is
// O_NONBLOCK with fstat() of the fd deciding, in case the path was replaced
// in between.
int readRegular(const std::string &path, std::string *out, std::string *why)
{
	struct stat st {};
	if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
		return notRegular(st.st_mode, why);
	const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
	if (fd < 0)
		return fromErrno(errno, why);
	int ret = 0;
	if (::fstat(fd, &st) < 0) {
		ret = fromErrno(errno, why);
	} else if (!S_ISREG(st.st_mode)) {
		ret = notRegular(st.st_mode, why);
	} else if (st.st_size > kMaxFileSize) {
		*why = "file too large: " + std::to_string(st.st_size) + " bytes; " + limitText();
		ret = -EFBIG;
	}
	std::string text;
	char buf[4096];
	while (ret == 0) {
		const ssize_t n = ::read(fd, buf, sizeof(buf));
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0) {
			ret = fromErrno(errno, why);
		} else if (n == 0) {
			break;
		} else if (text.size() + static_cast<std::size_t>(n) > kMaxFileSize) {
			// It grew while being read, or it is a /proc file (size 0).
			*why = "file too large: it grew past the limit while being read (" +
			       std::to_string(st.st_size) + " bytes when opened); " + limitText();
			ret = -EFBIG;
		} else {
			text.append(buf, static_cast<std::size_t>(n));
		}
	}
	::close(fd);
	if (ret == 0)
		*out = std::move(text);
	return ret;
}

} // namespace

namespace cfg {

int readTextFile(const std::string &path, std::string *out, std::vector<ConfigError> &errors)
{
	errors.clear();
	std::string why;
	const int ret = readRegular(path, out, &why);
	if (ret < 0)
		errors.push_back(ConfigError{path, 0, 0, "", "cannot read: " + why});
	return ret;
}

} // namespace cfg

int loadConfigFile(const std::string &path, Config &out, std::vector<ConfigError> &errors)
{
	std::string text;
	const int ret = cfg::readTextFile(path, &text, errors);
	if (ret < 0)
		return ret;
	return loadConfigString(text, path, out, errors);
}

std::string ConfigError::format() const
{
	std::string s = file + ":";
	if (line > 0)
		s += std::to_string(line) + ":" + std::to_string(column) + ":";
	if (!key_path.empty())
		s += " " + key_path + ":";
	return s + " " + reason;
}

} // namespace bb
