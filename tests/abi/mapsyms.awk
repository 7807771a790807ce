# Print "NODE SYMBOL" for every global symbol of a GNU ld version script.
# Handles /* */ and # comments, several symbols per line, nodes in any order.
{
    line = $0
    sub(/#.*/, "", line)
    while (line != "") {
        if (incomment) {
            e = index(line, "*/")
            if (e == 0) { line = ""; break }
            line = substr(line, e + 2); incomment = 0; continue
        }
        s = index(line, "/*")
        if (s > 0) {
            rest = substr(line, s + 2); line = substr(line, 1, s - 1)
            e = index(rest, "*/")
            if (e == 0) incomment = 1; else line = line " " substr(rest, e + 2)
            if (!incomment) continue
        }
        break
    }
    text = text " " line
}
END {
    gsub(/[{};:]/, " & ", text)
    n = split(text, tok, /[ \t\r\n]+/)
    node = ""; mode = ""; depth = 0
    for (i = 1; i <= n; i++) {
        t = tok[i]
        if (t == "") continue
        if (t == "{") { depth++; continue }
        if (t == "}") { depth--; if (depth == 0) { node = ""; mode = "" } continue }
        if (t == ";" || t == ":") continue
        if (depth == 0) { if (tok[i + 1] == "{" || tok[i+1] == "") node = t; continue }
        if ((t == "global" || t == "local") && tok[i + 1] == ":") { mode = t; continue }
        if (mode == "global") print node, t
    }
}
