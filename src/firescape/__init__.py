from firescape.building import default_building, generate_building, load_building

__all__ = ["default_building", "generate_building", "load_building"]
