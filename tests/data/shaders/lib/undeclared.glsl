// Line 4 uses an undeclared name: a semantic error, which Mesa reports without the source
// string number of #line.
float undeclared() {
    return notDeclaredAnywhere * 2.0;
}
