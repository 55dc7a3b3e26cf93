// does not load: the second action lacks its closing parenthesis
() = testNothing() {
}

() = testBroken( {
}
