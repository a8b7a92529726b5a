// implemented by the scene stage
