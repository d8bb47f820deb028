# Integration tests that cross components; unit tests live beside their code.
