# scene file tests
