"""chores' plan executive: interprets the plans of the Prolog knowledge base against the
simulator, with fluents, monitors and failure recovery."""
