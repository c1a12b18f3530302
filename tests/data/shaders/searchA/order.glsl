float orderValue() { return 1.0; }
