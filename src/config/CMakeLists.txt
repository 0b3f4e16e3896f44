# sources of src/config are added here
