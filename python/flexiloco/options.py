"""Command-line values shared by the studies' entry points."""


def pair(parser, option, item, number_name=False):
    """`NAME=NUMBER` of `option` as (NAME, float), NAME a float too when `number_name`; a
    parser error otherwise."""
    name, _, value = item.partition("=")
    try:
        return (float(name) if number_name else name), float(value)
    except ValueError:
        parser.error(f"{option} {item!r}: expected {'NUMBER' if number_name else 'NAME'}=NUMBER")
