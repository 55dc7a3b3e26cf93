// no test actions here: no container for this file
() = tidy() {
}
