# sources of src/integration are added here
