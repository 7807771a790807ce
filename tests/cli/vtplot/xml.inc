# Helpers for the vtplot cases (sourced, not a case: the runner takes *.sh).
# need_xmllint: skip the case (exit 77) when xmllint is not installed.
need_xmllint() {
    command -v xmllint > /dev/null 2>&1 || { echo "xmllint not found (libxml2-utils)"; exit 77; }
}
# xp FILE XPATH: the value of an XPath expression (SVG elements by local-name()).
xp() {
    printf '%s\n' "$(xmllint --xpath "$2" "$1")"
}
# panels FILE: the number of <g class="panel"> elements
panels() {
    xp "$1" 'count(//*[local-name()="g"][@class="panel"])'
}
# texts FILE XPATH: the text of each matching element, one a line
texts() {
    n=$(xmllint --xpath "count($2)" "$1")
    i=1
    while [ "$i" -le "$n" ]; do
        printf '%s\n' "$(xmllint --xpath "string(($2)[$i])" "$1")"
        i=$((i + 1))
    done
}
