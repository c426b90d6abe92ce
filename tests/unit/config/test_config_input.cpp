// SPDX-License-Identifier: MIT
// What reaches the YAML parser at all: control characters are refused at
// their line:col (yaml-cpp would read "<NUL>x41" as an escape), only regular
// files of at most 1 MiB are read, and reading never blocks (a FIFO given as
// the config path hung check-config).
#include <bb/config/config.h>

#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <future>
#include <sstream>
#include <string>
#include <vector>

namespace {

const char *const kNotAllowed = ") is not allowed (of the control characters only tab, CR and LF are)";

std::string all(const std::vector<bb::ConfigError> &errors)
{
	std::string s;
	for (const auto &e : errors)
		s += e.format() + "\n";
	return s;
}

std::string controlReason(unsigned char c, const char *name)
{
	char hex[8];
	std::snprintf(hex, sizeof(hex), "0x%02x", c);
	return std::string("control character ") + hex + " (" + name + kNotAllowed;
}

std::vector<bb::ConfigError> stringErrors(const std::string &text)
{
	bb::Config out;
	std::vector<bb::ConfigError> errors;
	EXPECT_EQ(bb::loadConfigString(text, "(recorded bb.config)", out, errors), -EINVAL) << "loaded: " << text;
	return errors;
}

// A directory of its own under $TMPDIR, removed with what the test put in it.
class TempDir {
public:
	TempDir()
	{
		const char *tmp = std::getenv("TMPDIR");
		std::string tmpl = std::string(tmp && *tmp ? tmp : "/tmp") + "/bb-config-input-XXXXXX";
		if (mkdtemp(tmpl.data()))
			path_ = tmpl;
	}
	~TempDir()
	{
		for (const std::string &f : files_)
			::unlink(f.c_str());
		if (!path_.empty())
			::rmdir(path_.c_str());
	}
	TempDir(const TempDir &) = delete;
	TempDir &operator=(const TempDir &) = delete;

	bool ok() const { return !path_.empty(); }
	const std::string &path() const { return path_; }

	// @name in the directory, to be removed at the end.
	std::string file(const std::string &name)
	{
		files_.push_back(path_ + "/" + name);
		return files_.back();
	}

	std::string write(const std::string &name, const std::string &content)
	{
		const std::string p = file(name);
		std::ofstream f(p, std::ios::binary);
		f << content;
		return p;
	}

private:
	std::string path_;
	std::vector<std::string> files_;
};

struct Outcome {
	int ret = 0;
	std::vector<bb::ConfigError> errors;
};

// loadConfigFile(@path) on a thread. A load that has not returned after 5 s
// (it returns at once) fails the test and is then released by opening and
// closing the write end of @fifo, when given: that ends a blocked open() and
// gives a blocked read() its end of file, so a regression fails instead of
// hanging the suite.
Outcome loadWithTimeout(const std::string &path, const std::string &fifo = "")
{
	std::future<Outcome> f = std::async(std::launch::async, [path] {
		Outcome o;
		bb::Config cfg;
		o.ret = bb::loadConfigFile(path, cfg, o.errors);
		return o;
	});
	if (f.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
		ADD_FAILURE() << "loadConfigFile(" << path << ") blocked";
		if (!fifo.empty()) {
			const int w = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
			if (w >= 0)
				::close(w);
		}
	}
	return f.get();
}

void expectCannotRead(const Outcome &o, const std::string &path, int ret, const std::string &reason)
{
	EXPECT_EQ(o.ret, ret) << all(o.errors);
	ASSERT_EQ(o.errors.size(), 1u) << all(o.errors);
	EXPECT_EQ(o.errors[0].format(), path + ": cannot read: " + reason);
}

} // namespace

TEST(ConfigInput, NulInAValueIsNotReadAsAnEscape)
{
	// GIVEN the user's report: a NUL that yaml-cpp read as "\x41", so the
	// device opened was "/tmp/xA".
	const std::string text("version: 1\nsensors:\n  serial:\n    - {name: a, device: /tmp/x\0x41}\n", 66);
	// WHEN it is loaded THEN the NUL is the one error, at 4:31.
	const std::vector<bb::ConfigError> e = stringErrors(text);
	ASSERT_EQ(e.size(), 1u) << all(e);
	EXPECT_EQ(e[0].format(), "(recorded bb.config):4:31: " + controlReason(0, "NUL"));
}

TEST(ConfigInput, EveryC0ControlButTabCrLfAndDelInKeysValuesAndComments)
{
	static const char *const kNames[32] = {"NUL", "SOH", "STX", "ETX", "EOT", "ENQ", "ACK", "BEL",
					       "BS",  "HT",  "LF",  "VT",  "FF",  "CR",  "SO",  "SI",
					       "DLE", "DC1", "DC2", "DC3", "DC4", "NAK", "SYN", "ETB",
					       "CAN", "EM",  "SUB", "ESC", "FS",  "GS",  "RS",  "US"};
	for (int c = 0; c < 0x80; ++c) {
		if ((c >= 0x20 && c < 0x7f) || c == '\t' || c == '\n' || c == '\r')
			continue;
		const std::string b(1, static_cast<char>(c));
		const char *name = c == 0x7f ? "DEL" : kNames[c];
		SCOPED_TRACE(name);
		// GIVEN the byte in a comment, a key and a value
		const std::string text = "version: 1 # one" + b + "\n" +
					 "overlays:\n"
					 "  gr" + b + "id: true\n"
					 "outputs:\n"
					 "  recording: {directory: /var/lib/b" + b + "b}\n";
		// THEN each is reported where it is, in file order, and nothing else.
		const std::vector<bb::ConfigError> e = stringErrors(text);
		ASSERT_EQ(e.size(), 3u) << all(e);
		const std::string reason = controlReason(static_cast<unsigned char>(c), name);
		EXPECT_EQ(e[0].format(), "(recorded bb.config):1:17: " + reason);
		EXPECT_EQ(e[1].format(), "(recorded bb.config):3:5: " + reason);
		EXPECT_EQ(e[2].format(), "(recorded bb.config):5:36: " + reason);
	}
}

TEST(ConfigInput, TabCrLfAreAllowedAndOnlyLfStartsALine)
{
	// GIVEN CRLF line ends and tabs where YAML allows them, THEN it loads.
	bb::Config cfg;
	std::vector<bb::ConfigError> errors;
	EXPECT_EQ(bb::loadConfigString("version: 1\t# tab\r\noverlays:\r\n  grid: true\r\n", "<crlf>", cfg, errors), 0)
		<< all(errors);
	// GIVEN a control byte after CRLF lines and after a lone CR, THEN lines
	// are counted at LF and columns in bytes, as in yaml-cpp's own errors.
	std::vector<bb::ConfigError> e = stringErrors("version: 1\r\n# a\x01\r\n");
	ASSERT_EQ(e.size(), 1u) << all(e);
	EXPECT_EQ(e[0].line, 2);
	EXPECT_EQ(e[0].column, 4);
	e = stringErrors("version: 1 # a\rb\x02\n");
	ASSERT_EQ(e.size(), 1u) << all(e);
	EXPECT_EQ(e[0].line, 1);
	EXPECT_EQ(e[0].column, 17);
	e = stringErrors("version: 1\n# caf\xc3\xa9\x7f\n");
	ASSERT_EQ(e.size(), 1u) << all(e);
	EXPECT_EQ(e[0].line, 2);
	EXPECT_EQ(e[0].column, 8);
}

TEST(ConfigInput, ManyControlBytesAreListedUpToTenThenCounted)
{
	// GIVEN 25 NULs (as in a binary file given by mistake)
	const std::vector<bb::ConfigError> e = stringErrors("version: 1\n#" + std::string(25, '\0') + "\n");
	// THEN the first ten are listed and the rest summed up at the eleventh.
	ASSERT_EQ(e.size(), 11u) << all(e);
	for (int i = 0; i < 10; ++i) {
		EXPECT_EQ(e[i].line, 2);
		EXPECT_EQ(e[i].column, 2 + i);
	}
	EXPECT_EQ(e[10].format(), "(recorded bb.config):2:12: 15 more control characters from here on");
}

TEST(ConfigInput, Utf16IsNamedNotListedAsNuls)
{
	std::string utf16le = "\xff\xfe";
	for (const char c : std::string("version: 1\n")) {
		utf16le += c;
		utf16le += '\0';
	}
	const std::vector<bb::ConfigError> e = stringErrors(utf16le);
	ASSERT_EQ(e.size(), 1u) << all(e);
	EXPECT_EQ(e[0].format(),
		  "(recorded bb.config):1:1: UTF-16 or UTF-32 text (it starts with a byte order mark); save it as UTF-8");
}

TEST(ConfigInput, CheckConfigReportsAControlByteInAFile)
{
	TempDir dir;
	ASSERT_TRUE(dir.ok());
	const std::string path =
		dir.write("nul.yaml", std::string("version: 1\nsensors:\n  serial:\n    - {name: a, device: /tmp/x\0x41}\n", 66));
	std::ostringstream out, err;
	EXPECT_EQ(bb::runCheckConfig(path, out, err), 2);
	EXPECT_EQ(out.str(), "");
	EXPECT_EQ(err.str(), path + ":4:31: " + controlReason(0, "NUL") + "\n");
}

TEST(ConfigInput, FifoIsRefusedAtOnce)
{
	// GIVEN a FIFO nobody writes to, directly and behind a symlink
	TempDir dir;
	ASSERT_TRUE(dir.ok());
	const std::string fifo = dir.file("bridgebox.yaml");
	ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
	const std::string link = dir.file("link.yaml");
	ASSERT_EQ(symlink(fifo.c_str(), link.c_str()), 0);
	// WHEN it is given as the config path THEN it is refused, not waited on.
	expectCannotRead(loadWithTimeout(fifo, fifo), fifo, -EBADFD, "a FIFO (named pipe), not a regular file");
	expectCannotRead(loadWithTimeout(link, fifo), link, -EBADFD, "a FIFO (named pipe), not a regular file");
	// AND check-config says so with exit 2.
	std::ostringstream out, err;
	std::future<int> rc = std::async(std::launch::async, [&] { return bb::runCheckConfig(fifo, out, err); });
	if (rc.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
		ADD_FAILURE() << "check-config blocked on a FIFO";
		const int w = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
		if (w >= 0)
			::close(w);
	}
	EXPECT_EQ(rc.get(), 2);
	EXPECT_EQ(err.str(), fifo + ": cannot read: a FIFO (named pipe), not a regular file\n");
}

TEST(ConfigInput, DevicesSocketsAndDirectoriesAreRefused)
{
	expectCannotRead(loadWithTimeout("/dev/null"), "/dev/null", -EBADFD, "a character device, not a regular file");
	TempDir dir;
	ASSERT_TRUE(dir.ok());
	expectCannotRead(loadWithTimeout(dir.path()), dir.path(), -EISDIR, "a directory, not a regular file");

	const std::string sock = dir.file("s");
	sockaddr_un a{};
	a.sun_family = AF_UNIX;
	ASSERT_LT(sock.size(), sizeof(a.sun_path));
	sock.copy(a.sun_path, sock.size());
	const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
	ASSERT_GE(fd, 0);
	ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr *>(&a), sizeof(a)), 0) << std::strerror(errno);
	expectCannotRead(loadWithTimeout(sock), sock, -EBADFD, "a socket, not a regular file");
	::close(fd);
}

TEST(ConfigInput, TooLargeFileNamesItsSizeAndTheLimit)
{
	TempDir dir;
	ASSERT_TRUE(dir.ok());
	// GIVEN a file of exactly 1 MiB: it is read.
	std::string text = "version: 1\n";
	text += std::string((1 << 20) - text.size() - 1, '#') + "\n";
	bb::Config cfg;
	std::vector<bb::ConfigError> errors;
	EXPECT_EQ(bb::loadConfigFile(dir.write("limit.yaml", text), cfg, errors), 0) << all(errors);
	// GIVEN one byte more, THEN the error says how big it is and the limit.
	const std::string big = dir.write("big.yaml", text + "\n");
	expectCannotRead(loadWithTimeout(big), big, -EFBIG,
			 "file too large: 1048577 bytes; the limit is 1048576 bytes (1 MiB)");
}
