# sources of src/geometry are added here
