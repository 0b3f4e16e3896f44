# sources of src/core are added here
