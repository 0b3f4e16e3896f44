# sources of src/laws are added here
