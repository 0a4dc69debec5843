# sedem_scene: YAML scene files -> SceneSpec (filled by the scene work)
