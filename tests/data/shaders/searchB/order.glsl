float orderValue() { return 2.0; }
