# editor: tessera-edit, built on engine/ (lands with the editor issue).
