# sources of src/contacts are added here
