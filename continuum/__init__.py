"""chute-seg continuum model: the 1D transient two-way coupled segregation model."""
