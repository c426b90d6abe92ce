// SPDX-License-Identifier: MIT
#include "calibrate_yaml.h"

#include "cli.h"

#include <bb/config/config.h>
#include <bb/config/yaml_document.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace bb::app {

namespace {

// What a new file starts with: the version the loader needs; the edit adds
// installation: camera: below it.
constexpr const char kNewFileHead[] =
	"# bridgebox configuration: the camera's calibration, written by `bridgebox calibrate`.\n"
	"# Every key left out takes its default (config/README.md); check with\n"
	"# `bridgebox check-config FILE`.\n"
	"version: 1\n";

void printErrors(const char *cmd, const std::vector<ConfigError> &errors)
{
	for (const ConfigError &e : errors)
		std::fprintf(stderr, "bridgebox %s: %s\n", cmd, e.format().c_str());
}

// Write @text to @path through a temporary file in its folder and rename.
int writeAtomically(const std::string &path, const std::string &text, mode_t mode, std::string *error)
{
	const size_t slash = path.rfind('/');
	std::string tmpl = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) +
			   ".bridgebox-calibrate.XXXXXX";
	std::vector<char> name(tmpl.begin(), tmpl.end());
	name.push_back('\0');
	const int fd = mkstemp(name.data());
	if (fd < 0) {
		*error = std::string("cannot create a temporary file beside it: ") + std::strerror(errno);
		return -errno;
	}
	size_t off = 0;
	int ret = 0;
	while (off < text.size()) {
		const ssize_t w = write(fd, text.data() + off, text.size() - off);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0) {
			ret = -errno;
			break;
		}
		off += size_t(w);
	}
	if (!ret && (fchmod(fd, mode) != 0 || fsync(fd) != 0))
		ret = -errno;
	if (close(fd) != 0 && !ret)
		ret = -errno;
	if (!ret && rename(name.data(), path.c_str()) != 0)
		ret = -errno;
	if (ret) {
		*error = std::strerror(-ret);
		unlink(name.data());
	}
	return ret;
}

} // namespace

std::string yamlList(const double *v, size_t n, const char *fmt, std::vector<double> *rounded)
{
	std::string s = "[";
	for (size_t i = 0; i < n; i++) {
		char buf[64];
		std::snprintf(buf, sizeof buf, fmt, v[i] == 0 ? 0.0 : v[i]); // no "-0"
		s += (i ? ", " : "") + std::string(buf);
		if (rounded)
			rounded->push_back(std::strtod(buf, nullptr));
	}
	return s + "]";
}

int writeCameraKeys(const char *cmd, const std::string &path_arg, const std::vector<vision::YamlEdit> &edits,
		    const std::function<bool(const Config &)> &check)
{
	// A symbolic link is followed: the file it names is replaced.
	std::string path = path_arg;
	char real[PATH_MAX];
	if (realpath(path_arg.c_str(), real))
		path = real;
	struct stat st;
	const bool exists = stat(path.c_str(), &st) == 0;
	std::string old_text;
	mode_t mode = 0644;
	std::vector<ConfigError> errors;
	if (exists) {
		if (cfg::readTextFile(path, &old_text, errors) != 0) {
			printErrors(cmd, errors);
			return kExitBadInput;
		}
		Config old_cfg;
		if (loadConfigString(old_text, path_arg, old_cfg, errors) != 0) {
			printErrors(cmd, errors);
			std::fprintf(stderr, "bridgebox %s: %s does not load as it is; fix it first (nothing written)\n",
				     cmd, path_arg.c_str());
			return kExitBadInput;
		}
		mode = st.st_mode & 07777;
	}
	std::string new_text, why;
	if (vision::setBlockKeys(exists ? old_text : std::string(kNewFileHead), {"installation", "camera"}, edits,
				 &new_text, &why) != 0) {
		std::fprintf(stderr,
			     "bridgebox %s: cannot edit %s: %s; set installation.camera by hand (nothing written)\n",
			     cmd, path_arg.c_str(), why.c_str());
		for (const vision::YamlEdit &e : edits)
			std::fprintf(stderr, "  %s: %s\n", e.key.c_str(), e.flow.c_str());
		return kExitFailure;
	}
	Config new_cfg;
	if (loadConfigString(new_text, path_arg + " (edited)", new_cfg, errors) != 0) {
		printErrors(cmd, errors);
		std::fprintf(stderr, "bridgebox %s: the edited %s would not load (nothing written)\n", cmd,
			     path_arg.c_str());
		return kExitFailure;
	}
	if (!check(new_cfg)) {
		std::fprintf(stderr, "bridgebox %s: the edited %s does not hold the values written (nothing written)\n",
			     cmd, path_arg.c_str());
		return kExitFailure;
	}
	if (exists && new_text == old_text) {
		std::printf("%s: unchanged\n", path_arg.c_str());
		return kExitOk;
	}
	std::fputs(vision::unifiedDiff(old_text, new_text, exists ? path_arg : "/dev/null", path_arg).c_str(), stdout);
	if (writeAtomically(path, new_text, mode, &why) != 0) {
		std::fprintf(stderr, "bridgebox %s: cannot write %s: %s (nothing written)\n", cmd, path_arg.c_str(),
			     why.c_str());
		return kExitFailure;
	}
	std::printf("%s: %s\n", path_arg.c_str(), exists ? "updated" : "written");
	return kExitOk;
}

} // namespace bb::app
