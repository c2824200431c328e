# GL conformance tests
