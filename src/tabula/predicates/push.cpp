// implemented by the predicates stage
