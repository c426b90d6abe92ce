// SPDX-License-Identifier: MIT
// Setting keys of a block mapping in YAML text, every other byte kept.
#include <bb/vision/yaml_patch.h>

#include <algorithm>
#include <cerrno>

namespace bb::vision {

namespace {

struct Lines {
	std::vector<std::string> v; // without line ends
	bool crlf = false;
	bool final_newline = true;
};

Lines splitLines(std::string_view text)
{
	Lines l;
	size_t pos = 0;
	while (pos < text.size()) {
		size_t nl = text.find('\n', pos);
		const bool last = nl == std::string_view::npos;
		if (last)
			nl = text.size();
		std::string line(text.substr(pos, nl - pos));
		if (!line.empty() && line.back() == '\r') {
			line.pop_back();
			l.crlf = true;
		}
		l.v.push_back(std::move(line));
		if (last)
			l.final_newline = false;
		pos = nl + 1;
	}
	return l;
}

std::string joinLines(const Lines &l)
{
	std::string s;
	const char *eol = l.crlf ? "\r\n" : "\n";
	for (size_t i = 0; i < l.v.size(); i++) {
		s += l.v[i];
		if (i + 1 < l.v.size() || l.final_newline)
			s += eol;
	}
	return s;
}

size_t indentOf(const std::string &line)
{
	size_t i = 0;
	while (i < line.size() && line[i] == ' ')
		i++;
	return i;
}

bool isContent(const std::string &line)
{
	const size_t i = indentOf(line);
	return i < line.size() && line[i] != '#';
}

bool isSeqItem(const std::string &line, size_t at)
{
	return at < line.size() && line[at] == '-' && (at + 1 == line.size() || line[at + 1] == ' ');
}

// The plain key at the line's indentation and the offset after its ':'.
bool keyAt(const std::string &line, std::string *key, size_t *after)
{
	const size_t b = indentOf(line);
	for (size_t i = b; i < line.size(); i++) {
		if (line[i] == ':' && (i + 1 == line.size() || line[i + 1] == ' ')) {
			*key = line.substr(b, i - b);
			*after = i + 1;
			return !key->empty();
		}
		if (line[i] == '#' && i > b && line[i - 1] == ' ')
			return false;
	}
	return false;
}

struct Entry {
	std::string key;
	size_t line = 0;  // the key's line
	size_t end = 0;   // one past the last content line of its value
	size_t after = 0; // offset after the ':'
};

struct Mapping {
	size_t indent = 0;  // of its keys (valid when entries is not empty)
	std::vector<Entry> entries;
};

// The entries of a block mapping held by lines [begin, end).
int mappingIn(const Lines &l, size_t begin, size_t end, Mapping *m, std::string *error)
{
	m->entries.clear();
	bool have = false;
	for (size_t i = begin; i < end; i++) {
		const std::string &s = l.v[i];
		if (!isContent(s))
			continue;
		if (s[indentOf(s)] == '\t') {
			*error = "line " + std::to_string(i + 1) + ": a tab in the indentation";
			return -EPROTO;
		}
		const size_t ind = indentOf(s);
		if (begin == 0 && ind == 0 && (s.rfind("---", 0) == 0 || s[0] == '%')) {
			if (have) {
				*error = "line " + std::to_string(i + 1) + ": a second YAML document";
				return -EPROTO;
			}
			continue;
		}
		if (!have) {
			m->indent = ind;
			have = true;
		}
		if (ind > m->indent || (ind == m->indent && isSeqItem(s, ind))) {
			if (m->entries.empty()) {
				*error = "line " + std::to_string(i + 1) + ": not a block mapping";
				return -EPROTO;
			}
			m->entries.back().end = i + 1;
			continue;
		}
		Entry e;
		if (ind < m->indent || !keyAt(s, &e.key, &e.after)) {
			*error = "line " + std::to_string(i + 1) + ": not a key of a block mapping";
			return -EPROTO;
		}
		for (const Entry &o : m->entries)
			if (o.key == e.key) {
				*error = "line " + std::to_string(i + 1) + ": '" + e.key + "' appears twice";
				return -EPROTO;
			}
		e.line = i;
		e.end = i + 1;
		m->entries.push_back(e);
	}
	return 0;
}

// Where an inline value ends (its trailing comment kept): the offset past a
// flow sequence's closing bracket (on this line or, for a multi-line one,
// *end_line past its last line) or past a plain scalar.
int inlineValue(const Lines &l, const Entry &e, size_t *value_begin, size_t *line_end, size_t *col_end,
		std::string *error)
{
	const std::string &s = l.v[e.line];
	size_t i = e.after;
	while (i < s.size() && s[i] == ' ')
		i++;
	*value_begin = i;
	if (i == s.size() || s[i] == '#') {
		*line_end = e.line;
		*col_end = i;
		return 1; // a block value below
	}
	const char c = s[i];
	if (c == '&' || c == '*' || c == '!' || c == '{' || c == '|' || c == '>') {
		*error = "line " + std::to_string(e.line + 1) + ": '" + e.key +
			 "' has an anchor, alias, tag, flow mapping or block scalar";
		return -EPROTO;
	}
	if (c != '[') {
		size_t j = s.find(" #", i);
		j = j == std::string::npos ? s.size() : j;
		while (j > i && s[j - 1] == ' ')
			j--;
		*line_end = e.line;
		*col_end = j;
		return 0;
	}
	int depth = 0;
	char quote = 0;
	for (size_t ln = e.line; ln < e.end; ln++) {
		const std::string &t = l.v[ln];
		for (size_t k = ln == e.line ? i : 0; k < t.size(); k++) {
			const char ch = t[k];
			if (quote) {
				if (ch == quote)
					quote = 0;
			} else if (ch == '"' || ch == '\'') {
				quote = ch;
			} else if (ch == '#' && k > 0 && t[k - 1] == ' ') {
				break;
			} else if (ch == '[') {
				depth++;
			} else if (ch == ']' && --depth == 0) {
				*line_end = ln;
				*col_end = k + 1;
				return 0;
			}
		}
	}
	*error = "line " + std::to_string(e.line + 1) + ": '" + e.key + "': unclosed '['";
	return -EPROTO;
}

int applyEdit(Lines &l, const Entry &e, size_t item_indent_default, const YamlEdit &ed, std::string *error)
{
	size_t vb = 0, le = 0, ce = 0;
	const int r = inlineValue(l, e, &vb, &le, &ce, error);
	if (r < 0)
		return r;
	const std::string &s = l.v[e.line];
	const std::string head = s.substr(0, e.after);
	std::vector<std::string> repl;
	if (r == 1) {
		// A block value: keep the key line's comment; rows stay a block.
		const std::string comment = s.substr(e.after);
		size_t item_indent = item_indent_default;
		for (size_t i = e.line + 1; i < e.end; i++)
			if (isContent(l.v[i])) {
				item_indent = indentOf(l.v[i]);
				break;
			}
		if (!ed.rows.empty()) {
			repl.push_back(head + comment);
			for (const std::string &row : ed.rows)
				repl.push_back(std::string(item_indent, ' ') + "- " + row);
		} else {
			std::string c = comment;
			while (!c.empty() && c[0] == ' ')
				c.erase(0, 1);
			repl.push_back(head + " " + ed.flow + (c.empty() ? "" : "  " + c));
		}
	} else {
		repl.push_back(head + " " + ed.flow + l.v[le].substr(ce));
		// A comment line or blank line inside a multi-line flow value goes too.
	}
	const size_t last = r == 1 ? e.end : le + 1;
	l.v.erase(l.v.begin() + long(e.line), l.v.begin() + long(last));
	l.v.insert(l.v.begin() + long(e.line), repl.begin(), repl.end());
	return 0;
}

std::vector<std::string> newKeyLines(const YamlEdit &ed, size_t indent)
{
	const std::string pad(indent, ' ');
	if (ed.rows.empty())
		return {pad + ed.key + ": " + ed.flow};
	std::vector<std::string> v{pad + ed.key + ":"};
	for (const std::string &row : ed.rows)
		v.push_back(pad + "  - " + row);
	return v;
}

} // namespace

int setBlockKeys(std::string_view text, const std::vector<std::string> &path, const std::vector<YamlEdit> &edits,
		 std::string *out, std::string *error)
{
	if (path.empty())
		return -EINVAL;
	Lines l = splitLines(text);
	for (const YamlEdit &ed : edits) {
		size_t begin = 0, end = l.v.size(), parent_indent = 0, step = 2;
		bool top = true;
		for (size_t depth = 0; depth <= path.size(); depth++) {
			Mapping m;
			const int r = mappingIn(l, begin, end, &m, error);
			if (r < 0)
				return r;
			// Siblings' indentation, else the parent's step (2 at the top).
			const size_t indent = !m.entries.empty() ? m.indent : top ? 0 : parent_indent + step;
			if (!top && !m.entries.empty())
				step = m.indent - parent_indent;
			const std::string &want = depth < path.size() ? path[depth] : ed.key;
			const Entry *found = nullptr;
			for (const Entry &e : m.entries)
				if (e.key == want)
					found = &e;
			if (!found) {
				// Add what is missing: the rest of the path, then the key.
				std::vector<std::string> add;
				for (size_t d = depth; d < path.size(); d++)
					add.push_back(std::string(indent + step * (d - depth), ' ') + path[d] + ":");
				for (std::string &s : newKeyLines(ed, indent + step * (path.size() - depth)))
					add.push_back(std::move(s));
				const size_t at = m.entries.empty() ? (top ? l.v.size() : begin) : m.entries.back().end;
				l.v.insert(l.v.begin() + long(at), add.begin(), add.end());
				break;
			}
			if (depth == path.size()) {
				const int a = applyEdit(l, *found, indent + 2, ed, error);
				if (a < 0)
					return a;
				break;
			}
			size_t vb = 0, le = 0, ce = 0;
			const int v = inlineValue(l, *found, &vb, &le, &ce, error);
			if (v < 0)
				return v;
			if (v != 1) {
				*error = "line " + std::to_string(found->line + 1) + ": '" + want +
					 "' is not a block mapping (flow style or a scalar)";
				return -EPROTO;
			}
			parent_indent = indent;
			top = false;
			begin = found->line + 1;
			end = found->end;
		}
	}
	*out = joinLines(l);
	return 0;
}

std::string unifiedDiff(std::string_view a, std::string_view b, const std::string &a_name, const std::string &b_name,
			int context)
{
	const std::vector<std::string> x = splitLines(a).v, y = splitLines(b).v;
	if (a == b)
		return "";
	size_t head = 0;
	while (head < x.size() && head < y.size() && x[head] == y[head])
		head++;
	size_t tail = 0;
	while (tail < x.size() - head && tail < y.size() - head && x[x.size() - 1 - tail] == y[y.size() - 1 - tail])
		tail++;
	const size_t n = x.size() - head - tail, m = y.size() - head - tail;
	// The edit script: ' ' kept, '-' from x, '+' from y.
	std::vector<std::pair<char, size_t>> ops; // (op, index into x or y)
	for (size_t i = 0; i < head; i++)
		ops.push_back({' ', i});
	if (n <= 4000 && m <= 4000 && n * m <= 4000000) {
		std::vector<std::vector<unsigned>> L(n + 1, std::vector<unsigned>(m + 1, 0));
		for (size_t i = n; i-- > 0;)
			for (size_t j = m; j-- > 0;)
				L[i][j] = x[head + i] == y[head + j] ? L[i + 1][j + 1] + 1 : std::max(L[i + 1][j], L[i][j + 1]);
		size_t i = 0, j = 0;
		while (i < n || j < m) {
			if (i < n && j < m && x[head + i] == y[head + j]) {
				ops.push_back({' ', head + i});
				i++;
				j++;
			} else if (i < n && (j == m || L[i + 1][j] >= L[i][j + 1])) {
				ops.push_back({'-', head + i++});
			} else {
				ops.push_back({'+', head + j++});
			}
		}
	} else {
		for (size_t i = 0; i < n; i++)
			ops.push_back({'-', head + i});
		for (size_t j = 0; j < m; j++)
			ops.push_back({'+', head + j});
	}
	for (size_t i = 0; i < tail; i++)
		ops.push_back({' ', x.size() - tail + i});
	std::string o = "--- " + a_name + "\n+++ " + b_name + "\n";
	const size_t ctx = size_t(context < 0 ? 0 : context);
	size_t k = 0;
	while (k < ops.size()) {
		while (k < ops.size() && ops[k].first == ' ')
			k++;
		if (k == ops.size())
			break;
		size_t start = k > ctx ? k - ctx : 0, stop = k;
		// Extend over changes closer than 2 * context kept lines apart.
		for (size_t gap = 0; stop < ops.size(); stop++) {
			gap = ops[stop].first == ' ' ? gap + 1 : 0;
			if (gap > 2 * ctx)
				break;
		}
		while (stop > k && ops[stop - 1].first == ' ')
			stop--;
		stop = std::min(ops.size(), stop + ctx);
		// Line numbers of the hunk's first line in x and y.
		size_t xa = 0, ya = 0, xn = 0, yn = 0;
		for (size_t q = 0; q < start; q++) {
			xa += ops[q].first != '+';
			ya += ops[q].first != '-';
		}
		std::string body;
		for (size_t q = start; q < stop; q++) {
			const char op = ops[q].first;
			xn += op != '+';
			yn += op != '-';
			body += op;
			body += op == '+' ? y[ops[q].second] : x[ops[q].second];
			body += '\n';
		}
		o += "@@ -" + std::to_string(xn ? xa + 1 : xa) + "," + std::to_string(xn) + " +" +
		     std::to_string(yn ? ya + 1 : ya) + "," + std::to_string(yn) + " @@\n" + body;
		k = stop;
	}
	return o;
}

} // namespace bb::vision
