// implemented by the geometry stage
