// SPDX-License-Identifier: MIT
#include <bb/eval/doc_section.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace bb::eval {

bool readDocument(const std::string &path, std::string *text)
{
	std::ifstream in(path);
	if (!in)
		return false;
	std::stringstream ss;
	ss << in.rdbuf();
	*text = ss.str();
	return true;
}

bool replaceMarkedSection(std::string *doc, const std::string &begin, const std::string &end,
			  const std::string &table)
{
	const size_t i = doc->find(begin), j = doc->find(end);
	if (i == std::string::npos || j == std::string::npos || j < i)
		return false;
	doc->replace(i + begin.size(), j - i - begin.size(), table);
	return true;
}

bool writeDocumentAtomically(const std::string &path, const std::string &text)
{
	const std::string tmp = path + ".tmp";
	std::ofstream out(tmp);
	out << text;
	out.close();
	return out && std::rename(tmp.c_str(), path.c_str()) == 0;
}

} // namespace bb::eval
